import { Geometry } from './geometry.js';

/** A UV sphere centred on the origin, with a seam of doubled vertices where u wraps. */
export function createSphere(radius = 1, widthSegments = 32, heightSegments = 16): Geometry {
  const position: number[] = [];
  const normal: number[] = [];
  const uv: number[] = [];
  const indices: number[] = [];
  for (let y = 0; y <= heightSegments; y++) {
    const v = y / heightSegments;
    const theta = v * Math.PI;
    for (let x = 0; x <= widthSegments; x++) {
      const u = x / widthSegments;
      const phi = u * Math.PI * 2;
      const nx = -Math.cos(phi) * Math.sin(theta);
      const ny = Math.cos(theta);
      const nz = Math.sin(phi) * Math.sin(theta);
      position.push(radius * nx, radius * ny, radius * nz);
      normal.push(nx, ny, nz);
      uv.push(u, 1 - v);
    }
  }
  const row = widthSegments + 1;
  for (let y = 0; y < heightSegments; y++) {
    for (let x = 0; x < widthSegments; x++) {
      const a = y * row + x;
      const b = a + row;
      // Counter-clockwise seen from outside; the pole rows have one degenerate triangle each.
      if (y !== 0) indices.push(a, b, a + 1);
      if (y !== heightSegments - 1) indices.push(a + 1, b, b + 1);
    }
  }
  return Geometry.fromAttributes(
    { position: new Float32Array(position), normal: new Float32Array(normal), uv: new Float32Array(uv) },
    indices,
  );
}

/** An axis-aligned box with a flat normal per face (24 vertices). */
export function createBox(width = 1, height = 1, depth = 1): Geometry {
  const position: number[] = [];
  const normal: number[] = [];
  const uv: number[] = [];
  const indices: number[] = [];
  const hx = width / 2,
    hy = height / 2,
    hz = depth / 2;
  // Each face: normal, then the u and v axes; corners go (−u,−v), (+u,−v), (+u,+v), (−u,+v).
  const faces: [number[], number[], number[]][] = [
    [
      [1, 0, 0],
      [0, 0, -1],
      [0, 1, 0],
    ],
    [
      [-1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
    [
      [0, 1, 0],
      [1, 0, 0],
      [0, 0, -1],
    ],
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
    [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
    ],
    [
      [0, 0, -1],
      [-1, 0, 0],
      [0, 1, 0],
    ],
  ];
  const half = [hx, hy, hz];
  for (const [n, u, v] of faces) {
    const base = position.length / 3;
    for (const [su, sv] of [
      [-1, -1],
      [1, -1],
      [1, 1],
      [-1, 1],
    ] as const) {
      for (let i = 0; i < 3; i++) position.push((n[i]! + su * u[i]! + sv * v[i]!) * half[i]!);
      normal.push(...n);
      uv.push((su + 1) / 2, (sv + 1) / 2);
    }
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return Geometry.fromAttributes(
    { position: new Float32Array(position), normal: new Float32Array(normal), uv: new Float32Array(uv) },
    indices,
  );
}

/** A plane in XY facing +Z, split into `segments` × `segments` quads. */
export function createPlane(width = 1, height = 1, segments = 1): Geometry {
  const position: number[] = [];
  const normal: number[] = [];
  const uv: number[] = [];
  const indices: number[] = [];
  for (let y = 0; y <= segments; y++) {
    for (let x = 0; x <= segments; x++) {
      const u = x / segments;
      const v = y / segments;
      position.push((u - 0.5) * width, (v - 0.5) * height, 0);
      normal.push(0, 0, 1);
      uv.push(u, v);
    }
  }
  const row = segments + 1;
  for (let y = 0; y < segments; y++) {
    for (let x = 0; x < segments; x++) {
      const a = y * row + x;
      indices.push(a, a + 1, a + row + 1, a, a + row + 1, a + row);
    }
  }
  return Geometry.fromAttributes(
    { position: new Float32Array(position), normal: new Float32Array(normal), uv: new Float32Array(uv) },
    indices,
  );
}
