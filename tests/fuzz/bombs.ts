// Bombs the harness builds itself (issue #32): small files that declare, or inflate to, far
// more than they hold. Each is built from valo's own FBX writer or by hand, never copied.
import { createDeflate, deflateSync } from 'node:zlib';
import { buildFBX, boxMesh } from '../../src/fbx/fbx-build';
import { readFBXTree, type FBXNode } from '../../src/fbx/fbx-tree';
import { writeFBXBinary } from '../../src/fbx/fbx-writer';

const GiB = 1 << 30;

/** A zlib stream of `bytes` zeros, from one repeated chunk (the whole is never allocated). */
export function zeroStream(bytes: number): Promise<Uint8Array> {
  const chunk = Buffer.alloc(Math.min(bytes, 64 << 20));
  const parts: Buffer[] = [];
  const z = createDeflate({ level: 9 });
  return new Promise((resolve, reject) => {
    z.on('data', (b: Buffer) => parts.push(b));
    z.on('end', () => resolve(new Uint8Array(Buffer.concat(parts))));
    z.on('error', reject);
    for (let left = bytes; left > 0; left -= chunk.length)
      z.write(left < chunk.length ? chunk.subarray(0, left) : chunk);
    z.end();
  });
}

/**
 * A box whose PolygonVertexIndex is a compressed stream that declares `count` elements: the
 * stream put in place of a plain array of the same length, so no record moves.
 */
function boxWithIndex(stream: Uint8Array, count: number): Uint8Array {
  const nodes = readFBXTree(buildFBX({ nodes: [{ name: 'box', mesh: boxMesh() }] })).nodes;
  const geometry = nodes.find((n) => n.name === 'Objects')!.children.find((n) => n.name === 'Geometry')!;
  const index = geometry.children.find((n) => n.name === 'PolygonVertexIndex') as FBXNode;
  index.props = [new Uint8Array(stream.length).fill(0xa5)];
  index.types = 'b';
  const file = writeFBXBinary(nodes, 7400, { compress: false });
  const marker = new Uint8Array(64).fill(0xa5);
  const at = Buffer.from(file).indexOf(Buffer.from(marker));
  if (at < 13) throw new Error('the placeholder array was not found');
  const dv = new DataView(file.buffer, file.byteOffset);
  file[at - 13] = 'i'.charCodeAt(0);
  dv.setUint32(at - 12, count, true);
  dv.setUint32(at - 8, 1, true); // encoding: deflate
  dv.setUint32(at - 4, stream.length, true);
  file.set(stream, at);
  return file;
}

/** An index that declares one element and carries a stream that inflates to a gigabyte. */
export async function deflateBomb(): Promise<Uint8Array> {
  return boxWithIndex(await zeroStream(GiB), 1);
}

/** An honest compressed index of a gigabyte: 2^28 polygon corners, as one small stream of zeros. */
export async function indexBomb(): Promise<Uint8Array> {
  return boxWithIndex(await zeroStream(GiB), GiB / 4);
}

const CRC = new Uint32Array(256).map((_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
/** CRC-32 as PNG chunks carry it. */
export function crc32(b: Uint8Array): number {
  let c = 0xffffffff;
  for (const x of b) c = CRC[(c ^ x) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function chunk(type: string, data: Uint8Array): Buffer {
  const body = Buffer.concat([Buffer.from(type, 'latin1'), data]);
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  body.copy(out, 4);
  out.writeUInt32BE(crc32(body), 8 + data.length);
  return out;
}

/** A valid PNG header declaring width × height RGBA, with one row of data: decoders size their output from the header. */
export function pngBomb(width = 20000, height = 20000): Uint8Array {
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr.set([8, 6, 0, 0, 0], 8);
  const row = deflateSync(Buffer.alloc(1 + width * 4));
  return new Uint8Array(
    Buffer.concat([
      Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
      chunk('IHDR', ihdr),
      chunk('IDAT', row),
      chunk('IEND', new Uint8Array(0)),
    ]),
  );
}

/** A box textured with `texture`, for the image bombs. */
export function texturedBox(texture: string): Uint8Array {
  return buildFBX({
    materials: [{ name: 'm', diffuse: [1, 1, 1], diffuseMap: { path: texture } }],
    nodes: [{ name: 'box', mesh: boxMesh(), materials: ['m'] }],
  });
}

/**
 * A zip whose central directory holds `entries` entries all pointing at one local entry: a
 * stream of `each` zeros, so a small archive asks for entries × each bytes.
 */
export function zipBomb(entries = 1000, each = 256 << 20): Uint8Array {
  const data = deflateSync(Buffer.alloc(Math.min(each, 64 << 20)), { level: 9 }); // declared larger than it is
  const name = (i: number) => Buffer.from(`bomb/${i}.fbx`);
  const local = Buffer.alloc(30);
  local.writeUInt32LE(0x04034b50, 0);
  local.writeUInt16LE(20, 4);
  local.writeUInt16LE(8, 8);
  local.writeUInt32LE(data.length, 18);
  local.writeUInt32LE(each, 22);
  local.writeUInt16LE(name(0).length, 26);
  const head = Buffer.concat([local, name(0), data]);
  const dir: Buffer[] = [];
  for (let i = 0; i < entries; i++) {
    const c = Buffer.alloc(46);
    c.writeUInt32LE(0x02014b50, 0);
    c.writeUInt16LE(20, 4);
    c.writeUInt16LE(20, 6);
    c.writeUInt16LE(8, 10);
    c.writeUInt32LE(data.length, 20);
    c.writeUInt32LE(each, 24);
    c.writeUInt16LE(name(i).length, 28);
    c.writeUInt32LE(0, 42); // every entry at the one local header
    dir.push(c, name(i));
  }
  const central = Buffer.concat(dir);
  const end = Buffer.alloc(22);
  end.writeUInt32LE(0x06054b50, 0);
  end.writeUInt16LE(entries, 8);
  end.writeUInt16LE(entries, 10);
  end.writeUInt32LE(central.length, 12);
  end.writeUInt32LE(head.length, 16);
  return new Uint8Array(Buffer.concat([head, central, end]));
}

/**
 * A valid, plain grid of n × n quads: no bomb, only a file whose load takes a while, for
 * the checks that a time-out or a cancel stops a load while it runs.
 */
export function gridModel(n = 600): Uint8Array {
  const positions: number[] = [];
  const polygons: number[][] = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) positions.push(i, Math.sin(i * j), j);
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i;
      polygons.push([a, a + 1, a + n + 2, a + n + 1]);
    }
  return buildFBX({ nodes: [{ name: 'grid', mesh: { positions, polygons } }] });
}
