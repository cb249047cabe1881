import { Geometry, Material, Mesh, Node, boundsRadius, createBox, isEmptyBounds, type Bounds } from 'valo';

/** Unlit-looking material: black diffuse and specular, colour from emission. */
function glow(name: string, rgb: [number, number, number]): Material {
  return new Material({ name, diffuse: [0, 0, 0], ambient: [0, 0, 0], specular: [0, 0, 0], emissive: rgb });
}

/** A grid of thin quads on the ground plane, spaced by a power of ten that suits the scene. */
function gridGeometry(half: number, step: number, width: number): Geometry {
  const position: number[] = [];
  const normal: number[] = [];
  const indices: number[] = [];
  const quad = (x0: number, z0: number, x1: number, z1: number) => {
    const b = position.length / 3;
    position.push(x0, 0, z0, x1, 0, z0, x1, 0, z1, x0, 0, z1);
    normal.push(0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0);
    indices.push(b, b + 2, b + 1, b, b + 3, b + 2);
  };
  for (let v = -half; v <= half + 1e-9; v += step) {
    quad(v - width, -half, v + width, half);
    quad(-half, v - width, half, v + width);
  }
  return Geometry.fromAttributes({ position: new Float32Array(position), normal: new Float32Array(normal) }, indices);
}

/** Grid and axes sized to `bounds`: X red, Y green, Z blue. */
export function createHelpers(bounds: Bounds): Node {
  const r = isEmptyBounds(bounds) ? 1 : Math.max(boundsRadius(bounds), 1e-3);
  const step = 10 ** Math.floor(Math.log10(r));
  const half = Math.ceil((r * 1.2) / step) * step;
  const root = new Node({ name: 'helpers' });
  const y = isEmptyBounds(bounds) ? 0 : bounds.min[1]!;
  const grid = new Mesh(gridGeometry(half, step, step * 0.006), [glow('grid', [0.09, 0.1, 0.12])], undefined, 'grid');
  const gridNode = new Node({ name: 'grid', mesh: grid, position: [0, y, 0] });
  gridNode.mesh!.materials[0]!.doubleSided = true;
  root.add(gridNode);
  const t = step * 0.015;
  const len = half * 0.5;
  const axis = (
    name: string,
    size: [number, number, number],
    at: [number, number, number],
    rgb: [number, number, number],
  ) =>
    root.add(new Node({ name, mesh: new Mesh(createBox(...size), [glow(name, rgb)], undefined, name), position: at }));
  axis('x axis', [len, t, t], [len / 2, y, 0], [0.7, 0.15, 0.15]);
  axis('y axis', [t, len, t], [0, y + len / 2, 0], [0.15, 0.6, 0.15]);
  axis('z axis', [t, t, len], [0, y, len / 2], [0.2, 0.3, 0.8]);
  return root;
}

export interface BoneLines {
  node: Node;
  /** Follows the bones' world matrices now. */
  update(): void;
  /** Puts back the skinned meshes' own opacity. */
  dispose(): void;
}

/**
 * Each bone of the scene's skins as a line to its parent bone: two crossed thin quads,
 * rewritten each frame from the bones' world matrices. The skinned meshes fade while the
 * bones show, since the bones are inside them.
 */
export function createBoneLines(scene: Node): BoneLines {
  const bones = new Set<Node>();
  const faded: [Material, number][] = [];
  scene.traverse((n) => {
    const skin = n.mesh?.skin;
    if (!skin) return;
    for (const b of skin.bones) bones.add(b);
    for (const m of n.mesh!.materials)
      if (!faded.some(([f]) => f === m)) {
        faded.push([m, m.opacity]);
        m.opacity = Math.min(m.opacity, 0.35);
      }
  });
  const segments = [...bones].filter((b) => b.parent && bones.has(b.parent));
  scene.updateWorldMatrix();
  const r = Math.max(boundsRadius(scene.worldBounds()), 1e-3);
  const width = r * 0.006;
  const count = Math.max(segments.length, 1) * 8;
  const position = new Float32Array(count * 3);
  const indices: number[] = [];
  for (let s = 0; s < segments.length; s++)
    for (let q = 0; q < 2; q++) {
      const b = s * 8 + q * 4;
      indices.push(b, b + 1, b + 2, b, b + 2, b + 3);
    }
  const geometry = Geometry.fromAttributes({ position, normal: new Float32Array(count * 3).fill(1) }, indices);
  const material = new Material({
    name: 'bones',
    diffuse: [0, 0, 0],
    ambient: [0, 0, 0],
    specular: [0, 0, 0],
    emissive: [1, 0.6, 0.1],
  });
  material.doubleSided = true;
  const node = new Node({ name: 'bones', mesh: new Mesh(geometry, [material], undefined, 'bones') });
  const view = new Float32Array(geometry.vertices);
  const stride = geometry.layout.stride / 4;
  const update = () => {
    scene.updateWorldMatrix();
    segments.forEach((b, s) => {
      const p = b.parent!.worldMatrix,
        c = b.worldMatrix;
      const a = [p[12]!, p[13]!, p[14]!],
        e = [c[12]!, c[13]!, c[14]!];
      // Two quads along the segment, one widened in X and Z, one in Y.
      const offsets = [
        [width, 0, width],
        [0, width, 0],
      ];
      offsets.forEach((o, q) => {
        const corners = [
          [a[0]! - o[0]!, a[1]! - o[1]!, a[2]! - o[2]!],
          [a[0]! + o[0]!, a[1]! + o[1]!, a[2]! + o[2]!],
          [e[0]! + o[0]!, e[1]! + o[1]!, e[2]! + o[2]!],
          [e[0]! - o[0]!, e[1]! - o[1]!, e[2]! - o[2]!],
        ];
        corners.forEach((v, k) => view.set(v, (s * 8 + q * 4 + k) * stride));
      });
    });
    geometry.changed();
  };
  update();
  return {
    node,
    update,
    dispose: () => {
      for (const [m, opacity] of faded) m.opacity = opacity;
    },
  };
}
