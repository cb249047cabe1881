import { LoadingManager, SkinnedMesh, Texture, type Object3D } from 'three';
import { FBXLoader, type FBXTree } from './third_party/FBXLoader.js';

export interface FBXLoaderRun {
  group: Object3D;
  /** What FBXLoader printed with console.warn while parsing. */
  warnings: string[];
  /** Blobs FBXLoader made for embedded images, by URL; revoke with `release()`. */
  blobs: Map<string, Blob>;
  release(): void;
}

/**
 * Runs three's FBXLoader where there is no DOM (a worker, Node). Every texture it asks for
 * is handed back as a placeholder carrying the URL, so the bridge resolves and decodes
 * images itself. `window` is lent for the camera aspect FBXLoader reads; console.warn
 * and URL.createObjectURL are watched, and SkinnedMesh.normalizeSkinWeights is idle, for
 * the length of the (synchronous) parse only. three.js normalises skin weights and binds
 * every vertex without any to bone 0; the file's own weights are kept instead, so a vertex
 * no cluster names stays with its mesh (src/fbx/skin.ts), as the FBX SDK leaves it.
 * It parses the file's bytes, or a tree valo already read (src/fbx/loader-tree.ts).
 */
export function runFBXLoader(input: ArrayBuffer | FBXTree): FBXLoaderRun {
  const manager = new LoadingManager();
  const handler = {
    path: '',
    setPath(p: string) {
      this.path = p ?? '';
      return this;
    },
    load(url: string) {
      const t = new Texture();
      t.userData = { valoUrl: url };
      return t;
    },
  };
  manager.addHandler(/.*/, handler as never);
  const warnings: string[] = [];
  const blobs = new Map<string, Blob>();
  const g = globalThis as { window?: unknown };
  const hadWindow = 'window' in g;
  const warn = console.warn;
  const createObjectURL = URL.createObjectURL;
  const normalize = Object.getOwnPropertyDescriptor(SkinnedMesh.prototype, 'normalizeSkinWeights');
  SkinnedMesh.prototype.normalizeSkinWeights = () => {};
  if (!hadWindow) g.window = { innerWidth: 1, innerHeight: 1 };
  console.warn = (...args: unknown[]) => void warnings.push(args.map(String).join(' '));
  URL.createObjectURL = (obj: Blob | MediaSource) => {
    const url = createObjectURL.call(URL, obj);
    if (obj instanceof Blob) blobs.set(url, obj);
    return url;
  };
  try {
    const group = new FBXLoader(manager).parse(input, '');
    return {
      group,
      warnings,
      blobs,
      release: () => {
        for (const url of blobs.keys()) URL.revokeObjectURL(url);
      },
    };
  } catch (e) {
    for (const url of blobs.keys()) URL.revokeObjectURL(url);
    throw e;
  } finally {
    if (!hadWindow) delete g.window;
    console.warn = warn;
    URL.createObjectURL = createObjectURL;
    if (normalize) Object.defineProperty(SkinnedMesh.prototype, 'normalizeSkinWeights', normalize);
  }
}
