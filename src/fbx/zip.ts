// A zip of a model and its textures, read as an attacker's file must be: from its central
// directory, each entry checked against its local header, no two entries' data overlapping
// (a zip bomb points them all at one stream), each entry's ratio and the total held to the
// limits before anything is inflated, and each entry inflated into exactly the size it
// declares (fflate, which cannot grow past it). It runs in the worker, never on the page.
//
//   const files = readZip(bytes, 'models.zip', resolveLimits());
import { inflateSync } from 'fflate';
import { within, type Limits } from '../limits.js';
import { FBXLoadError } from './diagnostics.js';

const EOCD = 0x06054b50;
const CENTRAL = 0x02014b50;
const LOCAL = 0x04034b50;
/** The end record's fixed part, and the longest comment that may follow it (a 16-bit length). */
const EOCD_BYTES = 22;
const MAX_COMMENT = 0xffff;

interface Entry {
  name: string;
  method: number;
  flags: number;
  compressed: number;
  size: number;
  /** Where its data starts and ends in the archive. */
  from: number;
  to: number;
}

/** Whether the bytes start as a zip archive does (a local file header). */
export function isZip(bytes: Uint8Array): boolean {
  return bytes[0] === 0x50 && bytes[1] === 0x4b && bytes[2] === 0x03 && bytes[3] === 0x04;
}

/** The archive's files (folders and macOS resource forks left out), or FBXLoadError `ZIP_DAMAGED` / `FBX_LIMIT`. */
export function readZip(bytes: Uint8Array, file: string, limits: Limits): { name: string; bytes: Uint8Array }[] {
  const damaged = (why: string) =>
    new FBXLoadError('ZIP_DAMAGED', file, `the zip archive could not be read: ${why}. Zip the files again.`);
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const u16 = (p: number) => dv.getUint16(p, true);
  const u32 = (p: number) => dv.getUint32(p, true);
  // The end record is the archive's last, followed only by its comment.
  let eocd = -1;
  for (let p = bytes.length - EOCD_BYTES; p >= Math.max(0, bytes.length - EOCD_BYTES - MAX_COMMENT); p--)
    if (u32(p) === EOCD) {
      eocd = p;
      break;
    }
  if (eocd < 0) throw damaged('it has no end-of-archive record (truncated, or not a zip)');
  const count = u16(eocd + 10);
  const dirSize = u32(eocd + 12);
  const dirAt = u32(eocd + 16);
  if (count === 0xffff || dirAt === 0xffffffff) throw damaged('it is a ZIP64 archive, which valo does not read');
  try {
    within(limits, 'zipEntries', count, 'the entries of the zip');
  } catch (e) {
    throw new FBXLoadError('FBX_LIMIT', file, (e as Error).message, [], { cause: e });
  }
  if (dirAt + dirSize > eocd) throw damaged('its central directory lies outside the archive');
  const entries: Entry[] = [];
  let p = dirAt;
  for (let i = 0; i < count; i++) {
    if (p + 46 > eocd || u32(p) !== CENTRAL) throw damaged(`entry ${i + 1} of its directory is not where it should be`);
    const flags = u16(p + 8);
    const method = u16(p + 10);
    const compressed = u32(p + 20);
    const size = u32(p + 24);
    const nameLength = u16(p + 28);
    const extra = u16(p + 30);
    const comment = u16(p + 32);
    const local = u32(p + 42);
    if (p + 46 + nameLength > eocd) throw damaged(`entry ${i + 1}'s name runs past the directory`);
    const name = new TextDecoder().decode(bytes.subarray(p + 46, p + 46 + nameLength));
    p += 46 + nameLength + extra + comment;
    if (local + 30 > dirAt || u32(local) !== LOCAL) throw damaged(`${name}: its local header is missing`);
    const from = local + 30 + u16(local + 26) + u16(local + 28);
    const to = from + compressed;
    if (to > dirAt) throw damaged(`${name}: its data runs past the files into the directory`);
    entries.push({ name, method, flags, compressed, size, from, to });
  }
  // No two entries may share bytes: overlapping entries are how a small zip asks for gigabytes.
  const byPlace = [...entries].sort((a, b) => a.from - b.from);
  for (let i = 1; i < byPlace.length; i++)
    if (byPlace[i]!.from < byPlace[i - 1]!.to)
      throw damaged(`${byPlace[i]!.name} and ${byPlace[i - 1]!.name} share their data (a zip bomb's overlap)`);
  const wanted = entries.filter((e) => !e.name.endsWith('/') && !e.name.startsWith('__MACOSX/'));
  let total = 0;
  try {
    for (const e of wanted) {
      if (e.flags & 1) throw damaged(`${e.name} is encrypted`);
      if (e.method !== 0 && e.method !== 8)
        throw damaged(`${e.name} uses compression method ${e.method}; only stored and deflate are read`);
      if (e.method === 0 && e.size !== e.compressed) throw damaged(`${e.name} is stored, yet its sizes differ`);
      within(
        limits,
        'zipRatio',
        Math.ceil(e.size / Math.max(1, e.compressed)),
        `${e.name}'s inflated size over its compressed size`,
      );
      total += e.size;
      within(limits, 'inflatedBytes', total, 'the bytes the zip inflates to');
    }
  } catch (e) {
    if (e instanceof FBXLoadError) throw e;
    throw new FBXLoadError('FBX_LIMIT', file, (e as Error).message, [], { cause: e });
  }
  return wanted.map((e) => {
    const data = bytes.subarray(e.from, e.to);
    if (e.method === 0) return { name: e.name, bytes: data.slice() };
    // One byte more than declared shows a stream that runs on, which never grows past it.
    let out: Uint8Array;
    try {
      out = inflateSync(data, { out: new Uint8Array(e.size + 1) });
    } catch (err) {
      throw damaged(`${e.name} does not inflate (${(err as Error).message})`);
    }
    if (out.length !== e.size)
      throw damaged(`${e.name} inflates to ${out.length > e.size ? 'more' : 'fewer'} than its stated ${e.size} bytes`);
    return { name: e.name, bytes: out.slice() };
  });
}
