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
