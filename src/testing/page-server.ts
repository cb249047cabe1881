// The built viewer page (dist/web) and the user's files on a loopback address, for as long as
// a screenshot session runs. The user's files are a capability: each folder a model comes from
// is served under a random 128-bit id that only the page is told, through the same file rule
// as every other reader (src/node/files.ts: regular files inside the folder, links resolved).
// A model at the filesystem root shares only itself and the textures it names. Every request
// must name the bound loopback address as its Host, which stops DNS rebinding.
//
//   const server = await PageServer.start();
//   const prefix = server.serve('/models/hero', ['hero.fbx']); // '/__valo/files/<id>'
import { createServer, type IncomingMessage, type Server } from 'node:http';
import { existsSync, readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { randomBytes } from 'node:crypto';
import { dirname, extname, join, parse, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { AddressInfo } from 'node:net';
import { ValoError } from '../errors.js';
import { preflight } from '../fbx/preflight.js';
import { fileInside } from '../node/files.js';

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
};

/** dist/web: beside the compiled module in the package, or built in this repository. */
export function viewerRoot(): string {
  for (const rel of ['./web/', '../../dist/web/']) {
    const dir = fileURLToPath(new URL(rel, import.meta.url));
    if (existsSync(join(dir, 'index.html'))) return dir.replace(/[\\/]$/, '');
  }
  throw new ValoError('VIEWER_MISSING', "valo's built viewer page (dist/web) is missing; run npm run build.");
}

/** A folder shared with the page: all of it under the file rule, or only the names listed. */
interface Grant {
  dir: string;
  only: Set<string> | null;
}

const FILES = /^\/__valo\/files\/([0-9a-f]{32})(\/[^?#]*)(?:[?#].*)?$/;

/** The URL path's file relative to its folder, decoded, or null where it cannot be (bad escapes). */
function decoded(urlPath: string): string | null {
  try {
    const path = decodeURIComponent(urlPath).replace(/^\/+/, '');
    return path && !path.includes('\0') ? path : null;
  } catch {
    return null;
  }
}

/** Where a grant lets a relative path lead: a real path, or null (refused or not there). */
function granted(grant: Grant, relative: string): string | null {
  if (grant.only && !grant.only.has(relative.replace(/\\/g, '/').toLowerCase())) return null;
  const found = fileInside(grant.dir, relative);
  return found && 'path' in found ? found.path : null;
}

export class PageServer {
  private readonly grants = new Map<string, Grant>();
  private host = '';
  private constructor(
    private readonly server: Server,
    readonly url: string,
  ) {}

  static async start(root = viewerRoot()): Promise<PageServer> {
    let self: PageServer | undefined;
    const server = createServer(async (req, res) => {
      const path = self?.route(req, root) ?? null;
      const body = path ? await readFile(path).catch(() => null) : null;
      if (!body) {
        res.writeHead(404);
        res.end();
        return;
      }
      res.writeHead(200, {
        'content-type': TYPES[extname(path!).toLowerCase()] ?? 'application/octet-stream',
        'x-content-type-options': 'nosniff',
      });
      res.end(body);
    });
    await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
    const { port } = server.address() as AddressInfo;
    self = new PageServer(server, `http://127.0.0.1:${port}/`);
    self.host = `127.0.0.1:${port}`;
    return self;
  }

  /** The file a request may read, or null: a wrong Host, an unknown id, a path the rule refuses. */
  private route(req: IncomingMessage, root: string): string | null {
    if (req.headers.host !== this.host || req.method !== 'GET') return null;
    const url = req.url ?? '/';
    const m = FILES.exec(url);
    if (m) {
      const grant = this.grants.get(m[1]!);
      const relative = decoded(m[2]!);
      return grant && relative ? granted(grant, relative) : null;
    }
    if (url.startsWith('/__valo/')) return null;
    const page = url.split(/[?#]/)[0]!;
    const relative = decoded(page === '/' ? '/index.html' : page);
    return relative ? granted({ dir: root, only: null }, relative) : null;
  }

  /**
   * The URL path under which the page reads a folder's files. With `only`, just those
   * relative paths (and their base names) of it: what a folder at the filesystem root gets.
   */
  serve(dir: string, only?: readonly string[]): string {
    const grant: Grant = {
      dir: resolve(dir),
      only: only ? new Set(only.flatMap((n) => [n, n.split(/[\\/]/).at(-1)!]).map(normalName)) : null,
    };
    const key = grantKey(grant);
    for (const [id, g] of this.grants) if (grantKey(g) === key) return `/__valo/files/${id}`;
    const id = randomBytes(16).toString('hex');
    this.grants.set(id, grant);
    return `/__valo/files/${id}`;
  }

  /** The URL path of a model for the page, sharing its folder, or only itself and its textures where the folder is the filesystem root. */
  serveModel(path: string): string {
    const full = resolve(path);
    const dir = dirname(full);
    const name = full.slice(dir.length).replace(/^[\\/]+/, '');
    const prefix = parse(dir).root === dir ? this.serve(dir, [name, ...namedTextures(full)]) : this.serve(dir);
    return `${prefix}/${encodeURIComponent(name)}`;
  }

  close(): Promise<void> {
    this.server.closeAllConnections();
    return new Promise((r) => this.server.close(() => r()));
  }
}

function normalName(n: string): string {
  return n.replace(/\\/g, '/').replace(/^\.\//, '').toLowerCase();
}

function grantKey(g: Grant): string {
  return g.only ? `${g.dir}\0${[...g.only].sort().join('\0')}` : g.dir;
}

/** The texture paths an FBX file names (its Video and Texture objects), relative where it gives them so; none for other files. */
export function namedTextures(model: string): string[] {
  if (!/\.fbx$/i.test(model)) return [];
  let nodes: ReturnType<typeof preflight>['tree']['nodes'];
  try {
    nodes = preflight(new Uint8Array(readFileSync(model)), model).tree.nodes;
  } catch {
    return []; // the page reports the damage when it loads the file
  }
  const names: string[] = [];
  for (const o of nodes.find((n) => n.name === 'Objects')?.children ?? []) {
    if (o.name !== 'Video' && o.name !== 'Texture') continue;
    for (const c of o.children)
      if (['RelativeFilename', 'FileName', 'Filename'].includes(c.name) && typeof c.props[0] === 'string')
        names.push(c.props[0]);
  }
  return names;
}
