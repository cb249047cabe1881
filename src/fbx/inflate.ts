import { unzlibSync } from 'fflate';

/**
 * zlib streams inflated by the fastest means at hand: in Chromium, fflate given the output
 * size for small arrays and DecompressionStream from a few KiB up (fflate not given the
 * size, as FBXLoader calls it, grows its buffer as it goes); in Node, its own zlib at every
 * size. The crossover is measured in docs/benchmarks.md, "Against the targets".
 */

/**
 * Inflates one zlib stream into `target`, which it must fill exactly; throws (or rejects)
 * when the stream ends short or runs past it, without growing past the target.
 */
export type Inflater = (compressed: Uint8Array, target: Uint8Array) => Promise<void> | void;

/** Compressed arrays from this size go to DecompressionStream, smaller ones to fflate (see above). */
const STREAM_FROM = 4096;

type NodeZlib = {
  inflateSync(b: Uint8Array, o?: { maxOutputLength?: number }): Uint8Array;
  inflateRawSync(b: Uint8Array, o?: { maxOutputLength?: number }): Uint8Array;
};

/** Node's zlib, where this runs in Node. */
function nodeZlib(): NodeZlib | undefined {
  const proc = (
    globalThis as { process?: { versions?: { node?: string }; getBuiltinModule?: (id: string) => unknown } }
  ).process;
  return proc?.versions?.node && proc.getBuiltinModule
    ? (proc.getBuiltinModule('node:zlib') as NodeZlib | undefined)
    : undefined;
}

/** What an inflater made (up to one byte past the target) put in the target, which it must fit exactly. */
function fill(out: Uint8Array, target: Uint8Array): void {
  if (out.length !== target.length)
    throw new Error(
      out.length > target.length
        ? `inflates to more than ${target.length} bytes`
        : `inflates to ${out.length} bytes, expected ${target.length}`,
    );
  target.set(out);
}

/** Node's zlib into the target, which stops as soon as the stream runs past it. */
function zlibInflate(zlib: NodeZlib, compressed: Uint8Array, target: Uint8Array): void {
  let out: Uint8Array;
  try {
    // The deflate data inside the zlib wrapper, its checksum unchecked, as fflate and
    // FBXLoader take it: a stream whose only fault is its Adler-32 still reads.
    out =
      compressed.length > 2 && (compressed[0]! & 0x0f) === 8 && !(compressed[1]! & 0x20)
        ? zlib.inflateRawSync(compressed.subarray(2), { maxOutputLength: target.length + 1 })
        : zlib.inflateSync(compressed, { maxOutputLength: target.length + 1 });
  } catch (e) {
    if ((e as { code?: string }).code === 'ERR_BUFFER_TOO_LARGE')
      throw new Error(`inflates to more than ${target.length} bytes`);
    throw new Error(`does not inflate: ${(e as Error).message}`);
  }
  fill(out, target);
}

/** Node's zlib in Node; elsewhere fflate for small arrays and DecompressionStream (where there is one) for large. */
export function platformInflater(): Inflater {
  const zlib = nodeZlib();
  if (zlib) return (compressed, target) => zlibInflate(zlib, compressed, target);
  const stream = typeof DecompressionStream === 'function';
  return (compressed, target) =>
    stream && compressed.length >= STREAM_FROM ? streamInflate(compressed, target) : sizedInflate(compressed, target);
}

/**
 * A synchronous inflater, for arrays inflated when first read (src/fbx/fbx-tree.ts): Node's
 * zlib, which stops where a stream runs past its target; elsewhere fflate, which runs the
 * stream to its end without growing (in the worker, whose time-out bounds it).
 */
export function syncInflater(): (compressed: Uint8Array, target: Uint8Array) => void {
  const zlib = nodeZlib();
  return zlib ? (compressed, target) => zlibInflate(zlib, compressed, target) : sizedInflate;
}

export function sizedInflate(compressed: Uint8Array, target: Uint8Array): void {
  // fflate fills at most the buffer it is given: one byte more than the target tells a stream
  // that runs past its stated size (a deflate bomb) from one that fits, without growing.
  let out: Uint8Array;
  try {
    out = unzlibSync(compressed, { out: new Uint8Array(target.length + 1) });
  } catch (e) {
    throw new Error(`does not inflate: ${(e as Error).message}`);
  }
  fill(out, target);
}

export async function streamInflate(compressed: Uint8Array, target: Uint8Array): Promise<void> {
  const size = target.length;
  const stream = new DecompressionStream('deflate');
  const writer = stream.writable.getWriter();
  // Errors surface on the reader; the writer's own promises would only repeat them.
  writer.write(compressed as Uint8Array<ArrayBuffer>).catch(() => {});
  writer.close().catch(() => {});
  const reader = stream.readable.getReader();
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    if (n + value.length > size) {
      void reader.cancel();
      throw new Error(`inflates to more than ${size} bytes`);
    }
    target.set(value, n);
    n += value.length;
  }
  if (n !== size) throw new Error(`inflates to ${n} bytes, expected ${size}`);
}
