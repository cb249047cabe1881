// A file's skin deformers, from valo's own read: FBXLoader keeps the bind-pose geometry and
// its own bone inverses, and leaves the deformation to three.js's renderer. valo deforms as
// the FBX SDK and ufbx do (src/scene/deform.ts), from each cluster's Transform, which takes
// the mesh's space to the bone's at bind time (exporters write it as TransformLink⁻¹ times
// the mesh's bind world matrix).
import { mat4 } from 'gl-matrix';
import type { SkinningMethod } from '../scene/mesh.js';
import { child, type FBXDocument, type FBXNode } from './fbx-tree.js';

export type { SkinningMethod } from '../scene/mesh.js';

export interface SkinCluster {
  /** The mesh's space to the bone's, at bind time. */
  transform: mat4;
  /** The bone's world matrix at bind time. */
  transformLink: mat4;
}

export interface SkinDeformer {
  method: SkinningMethod;
  /** In FBXLoader's bone order (the skin's Cluster children as connected), which aSkinIndex counts. */
  clusters: SkinCluster[];
}

const key = (v: unknown) => String(Number(v));

function matrixOf(n: FBXNode | undefined): mat4 | null {
  const a = n?.props[0] ?? child(n, 'a')?.props[0];
  const values = ArrayBuffer.isView(a)
    ? Array.from(a as unknown as ArrayLike<number>, Number)
    : Array.isArray(a)
      ? a.map(Number)
      : [];
  return values.length === 16 && values.every(Number.isFinite) ? (mat4.clone(values as unknown as mat4) as mat4) : null;
}

/** Each geometry's skin deformer, by geometry id, from valo's own read of the file. */
export function skinDeformers(doc: FBXDocument): Map<string, SkinDeformer> {
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const skins = new Map<string, FBXNode>();
  const clusters = new Map<string, FBXNode>();
  for (const o of objects) {
    if (o.name !== 'Deformer') continue;
    if (o.props[2] === 'Skin') skins.set(key(o.props[0]), o);
    else if (o.props[2] === 'Cluster') clusters.set(key(o.props[0]), o);
  }
  const out = new Map<string, SkinDeformer>();
  if (!skins.size) return out;
  const members = new Map<string, SkinCluster[]>();
  const connections = doc.nodes.find((n) => n.name === 'Connections')?.children ?? [];
  for (const c of connections) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const [from, to] = [key(c.props[1]), key(c.props[2])];
    const cluster = clusters.get(from);
    if (cluster && skins.has(to)) {
      const transform = matrixOf(child(cluster, 'Transform')) ?? mat4.create();
      const transformLink = matrixOf(child(cluster, 'TransformLink')) ?? mat4.create();
      members.set(to, [...(members.get(to) ?? []), { transform, transformLink }]);
    }
  }
  for (const c of connections) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const [from, to] = [key(c.props[1]), key(c.props[2])];
    const skin = skins.get(from);
    if (!skin || out.has(to)) continue;
    const type = String(child(skin, 'SkinningType')?.props[0] ?? 'Linear');
    out.set(to, { method: /dual/i.test(type) ? 'dual-quaternion' : 'linear', clusters: members.get(from) ?? [] });
  }
  return out;
}
