// One input per message, in a child process the fuzz runner starts under a memory cap
// (prlimit --as, lanes.ts), in the repository's root, so that running out of memory is a finding and the run goes on:
// the TS bridge (FBX and zips), the .valo reader, the Node image decoders, and the screenshot
// server's URL handling (a server of its own, over a site with a secret beside the model).
import { mkdirSync, mkdtempSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import { connect } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ValoError } from '../../src/errors.ts';
import { loadInProcess } from '../../src/fbx/parse.ts';
import { readValo } from '../../src/format/valo-file.ts';
import { decodeImageNode } from '../../src/node/images.ts';
import { PageServer } from '../../src/testing/page-server.ts';
import type { UrlRequest } from './mutate-url.ts';

export interface FuzzJob {
  /** `self` only in a self-test child (lanes.ts): its name says how to misbehave. */
  target: 'fbx' | 'valo' | 'zip' | 'image' | 'url' | 'self';
  name: string;
  bytes: Uint8Array;
}

/** ok, error:CODE (a typed error or a refusal) or exception / leak, with a one-line detail. */
export interface FuzzOutcome {
  verdict: string;
  detail: string;
}

export function oneLine(s: string, max = 300): string {
  return s.replace(/[\t\r\n]+/g, ' ').slice(0, max);
}

/** What the served site holds: files the server may give, and a secret it must never give. */
const SECRET = 'VALO-FUZZ-SECRET';
let site: { server: PageServer; id: string; port: number; allowed: Set<string>; top: string } | undefined;

export async function serverSite(): Promise<NonNullable<typeof site>> {
  if (site) return site;
  const top = mkdtempSync(join(tmpdir(), 'valo-fuzz-site-'));
  const model = join(top, 'model');
  const viewer = join(top, 'viewer');
  mkdirSync(join(model, 'textures'), { recursive: true });
  mkdirSync(join(top, 'secret'));
  mkdirSync(viewer);
  const files: [string, string][] = [
    [join(model, 'hero.fbx'), readFileSync(join(process.cwd(), 'public/default/valo-default.fbx'), 'latin1')],
    [join(model, 'crate.tga'), 'crate'],
    [join(viewer, 'index.html'), '<!doctype html><title>viewer</title>'],
    [join(viewer, 'app.js'), 'export {};'],
  ];
  for (const [p, text] of files) writeFileSync(p, text, 'latin1');
  writeFileSync(join(top, 'secret', 'private.tga'), SECRET);
  symlinkSync(join(top, 'secret', 'private.tga'), join(model, 'link.tga'));
  symlinkSync(join(top, 'secret'), join(model, 'linkdir'));
  const server = await PageServer.start(viewer);
  const id = /files\/([0-9a-f]{32})\//.exec(server.serveModel(join(model, 'hero.fbx')))![1]!;
  site = { server, id, port: Number(new URL(server.url).port), allowed: new Set(files.map((f) => f[1])), top };
  return site;
}

/** One raw HTTP request (so that paths no client would send still go), and its answer. */
function request(port: number, text: string): Promise<Buffer> {
  return new Promise((resolve) => {
    const parts: Buffer[] = [];
    let size = 0;
    const socket = connect(port, '127.0.0.1', () => socket.write(text, 'latin1'));
    const done = () => resolve(Buffer.concat(parts));
    socket.on('data', (b: Buffer) => {
      if ((size += b.length) < 1 << 22) parts.push(b);
    });
    socket.on('end', done);
    socket.on('error', done);
    socket.setTimeout(5000, () => socket.destroy());
    socket.on('close', done);
  });
}

/** A chunked body's data. */
function dechunk(raw: string): string {
  let out = '';
  for (let p = 0; p < raw.length; ) {
    const eol = raw.indexOf('\r\n', p);
    const size = Number.parseInt(raw.slice(p, eol), 16);
    if (!(size > 0)) break;
    out += raw.slice(eol + 2, eol + 2 + size);
    p = eol + 4 + size;
  }
  return out;
}

async function runUrl(bytes: Uint8Array): Promise<FuzzOutcome> {
  const s = await serverSite();
  const fill = (t: string) =>
    t
      .replaceAll('{ID}', s.id.toUpperCase())
      .replaceAll('{id:31}', s.id.slice(0, 31))
      .replaceAll('{id}', s.id)
      .replaceAll('{port}', String(s.port));
  const req = JSON.parse(new TextDecoder().decode(bytes)) as UrlRequest;
  const head = `${req.method} ${fill(req.path)} HTTP/1.1\r\n${req.host === null ? '' : `Host: ${fill(req.host)}\r\n`}Connection: close\r\n\r\n`;
  const answer = await request(s.port, head);
  const text = answer.toString('latin1');
  if (text.includes(SECRET))
    return { verdict: 'leak', detail: oneLine(`${req.method} ${req.path}: the secret was served`) };
  const status = Number(/^HTTP\/1\.[01] (\d{3})/.exec(text)?.[1] ?? 0);
  if (!status) return { verdict: 'error:HTTP_CLOSED', detail: 'closed without an answer' };
  if (status >= 500) return { verdict: 'exception', detail: oneLine(`${req.path}: ${text.split('\r\n')[0]}`) };
  if (status !== 200) return { verdict: `error:HTTP_${status}`, detail: '' };
  const split = text.indexOf('\r\n\r\n');
  const raw = text.slice(split + 4);
  const body = /^transfer-encoding: *chunked/im.test(text.slice(0, split)) ? dechunk(raw) : raw;
  // A 200 must be one of the files the server was given to share (a HEAD answers without one).
  if (req.method === 'HEAD' || s.allowed.has(body)) return { verdict: 'ok', detail: '' };
  return { verdict: 'leak', detail: oneLine(`${req.path}: a file it was not given: ${body.slice(0, 60)}`) };
}

/** The self-test child's misbehaviours, so that a test can check the lane's verdicts on them. */
function misbehave(name: string): void {
  if (name === 'exit') process.exit(3);
  if (name === 'hang') for (;;);
  if (name === 'oom') {
    const held: number[][] = [];
    for (;;) held.push(new Array(1 << 20).fill(1.5));
  }
}

export async function runJob(job: FuzzJob): Promise<FuzzOutcome> {
  try {
    if (job.target === 'self') {
      if (process.env.VALO_FUZZ_SELF_TEST) misbehave(job.name);
      return { verdict: 'ok', detail: '' };
    }
    if (job.target === 'url') return await runUrl(job.bytes);
    if (job.target === 'valo') readValo(job.bytes, job.name);
    else if (job.target === 'image') await decodeImageNode(job.bytes, job.name);
    else
      await loadInProcess([{ name: job.name, data: job.bytes }], {
        // A zip's textures are decoded too: they come from the archive, not the disk.
        ...(job.target === 'zip' ? { imageDecoder: decodeImageNode } : { decodeImages: false }),
        timeoutMs: 20_000,
      });
    return { verdict: 'ok', detail: '' };
  } catch (e) {
    if (e instanceof ValoError) return { verdict: `error:${e.code}`, detail: oneLine(e.message) };
    const err =
      e instanceof Error ? `${e.name}: ${e.message} ${e.stack?.split('\n').slice(1, 3).join(' ') ?? ''}` : String(e);
    return { verdict: 'exception', detail: oneLine(err) };
  }
}

// Garbage collected after each input, so that each starts from the same footing under the
// cap rather than with what the inputs before it left (lanes.ts starts Node with --expose-gc).
const collect = (globalThis as { gc?: () => void }).gc ?? (() => {});
if (process.env.VALO_FUZZ_CHILD)
  process.on('message', (job: FuzzJob) => {
    void runJob(job).then((o) => {
      collect();
      process.send!(o);
    });
  });
if (process.env.VALO_FUZZ_CHILD) process.on('disconnect', () => process.exit(0));
