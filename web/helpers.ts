import { Geometry, Material, Mesh, Node, boundsRadius } from 'valo';

// The bones as lines, for the viewer's skeleton toggle. (The grid and axes are valo's own createHelpers.)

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
