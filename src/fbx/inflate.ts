import { unzlibSync } from 'fflate';

/**
 * zlib streams inflated by the fastest means at hand: in Chromium, fflate given the output
 * size for small arrays and DecompressionStream from a few KiB up (fflate not given the
 * size, as FBXLoader calls it, grows its buffer as it goes); in Node, its own zlib at every
 * size. The crossover is measured in docs/benchmarks.md, "Against the targets".
 */

/**
 * Inflates one zlib stream into `target`, which it must fill; throws (or rejects) when the
 * stream ends short. One that runs past the target is refused too, except by fflate, which
 * stops at the end of the target, as FBXLoader's own read stops at the stated count.
 */
export type Inflater = (compressed: Uint8Array, target: Uint8Array) => Promise<void> | void;

/** Compressed arrays from this size go to DecompressionStream, smaller ones to fflate (see above). */
const STREAM_FROM = 4096;

/** Node's zlib in Node; elsewhere fflate for small arrays and DecompressionStream (where there is one) for large. */
export function platformInflater(): Inflater {
  const proc = (
    globalThis as { process?: { versions?: { node?: string }; getBuiltinModule?: (id: string) => unknown } }
  ).process;
  const zlib =
    proc?.versions?.node && proc.getBuiltinModule
      ? (proc.getBuiltinModule('node:zlib') as
          | { inflateSync(b: Uint8Array, o?: { maxOutputLength?: number }): Uint8Array }
          | undefined)
      : undefined;
  if (zlib) {
    return (compressed, target) => {
      const out = zlib.inflateSync(compressed, { maxOutputLength: target.length + 1 });
      if (out.length !== target.length) throw new Error(`inflates to ${out.length} bytes, expected ${target.length}`);
      target.set(out);
    };
  }
  const stream = typeof DecompressionStream === 'function';
  return (compressed, target) =>
    stream && compressed.length >= STREAM_FROM ? streamInflate(compressed, target) : sizedInflate(compressed, target);
}

export function sizedInflate(compressed: Uint8Array, target: Uint8Array): void {
  const out = unzlibSync(compressed, { out: target });
  // fflate fills at most the buffer it is given, as FBXLoader reads at most the stated count; a stream that ends early comes back short.
  if (out.length !== target.length) throw new Error(`inflates to ${out.length} bytes, expected ${target.length}`);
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
