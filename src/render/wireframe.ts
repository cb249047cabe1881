import { Geometry } from '../scene/geometry.js';
import type { VertexLayout } from '../gl/vertex-array.js';

/**
 * The wireframe overlay needs a barycentric coordinate per triangle corner, which shared
 * vertices cannot carry. This expands the index buffer into one vertex per corner (made
 * only when the overlay is on). Triangle order is kept, so submesh ranges stay valid.
 */
export function expandForWireframe(g: Geometry): { vertices: ArrayBuffer; layout: VertexLayout; count: number } {
  const src = new Uint8Array(g.vertices);
  const stride = g.layout.stride + 12;
  const count = g.indices.length;
  const out = new Uint8Array(count * stride);
  const view = new DataView(out.buffer);
  for (let i = 0; i < count; i++) {
    const v = g.indices[i]!;
    out.set(src.subarray(v * g.layout.stride, (v + 1) * g.layout.stride), i * stride);
    const b = i * stride + g.layout.stride;
    for (let c = 0; c < 3; c++) view.setFloat32(b + c * 4, i % 3 === c ? 1 : 0, true);
  }
  const layout: VertexLayout = {
    stride,
    attributes: [...g.layout.attributes, { name: 'aBarycentric', size: 3, type: 'float', offset: g.layout.stride }],
  };
  return { vertices: out.buffer, layout, count };
}
