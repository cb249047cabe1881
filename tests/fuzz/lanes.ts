// Where the fuzz harness runs its inputs, each in a process with a memory cap, so that a
// crash, a hang or running out of memory is a finding and the run goes on. The TS side: one
// child (fuzz-child.ts) under `prlimit --as`, replaced after any of them; it runs bundled
// (esbuild), as plain JavaScript, since tsx's loader needs WebAssembly, whose reservations a
// 2 GiB address space cannot hold. The native side:
// valo-fuzz-target, which forks a child per input under its own address-space limit (or,
// built with the sanitizers, their allocation cap).
import { spawn, type ChildProcess, type ChildProcessWithoutNullStreams } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createInterface } from 'node:readline';
import { buildSync } from 'esbuild';
import { ROOT } from '../native-build.ts';
import type { FuzzJob, FuzzOutcome } from './fuzz-child.ts';

/** The address space each input's process may take: what issue #32 holds the bombs to. */
export const MEMORY_CAP = 2 * 1024 ** 3;

/** What a child's last words say when the cap stopped it. */
const OUT_OF_MEMORY = /out of memory|Allocation failed|Cannot allocate memory|ENOMEM|std::bad_alloc/i;

/** fuzz-child.ts and the sources it imports as one file, dependencies left to node_modules. */
let bundled: string | undefined;
function childScript(): string {
  if (bundled) return bundled;
  const outfile = join(ROOT, 'build/fuzz/fuzz-child.mjs');
  buildSync({
    entryPoints: [join(ROOT, 'tests/fuzz/fuzz-child.ts')],
    outfile,
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    packages: 'external',
    sourcemap: 'inline',
    logLevel: 'error',
  });
  bundled = outfile;
  return outfile;
}

export class ChildLane {
  private child: ChildProcess;
  private stderr = '';
  /** `selfTest`: the child takes `self` jobs that crash, hang or run out on purpose. */
  constructor(
    private readonly timeoutMs: number,
    private readonly selfTest = false,
  ) {
    this.child = this.spawn();
  }

  private spawn(): ChildProcess {
    const child = spawn(
      'prlimit',
      [`--as=${MEMORY_CAP}`, process.execPath, '--enable-source-maps', '--expose-gc', childScript()],
      {
        cwd: ROOT,
        stdio: ['ignore', 'ignore', 'pipe', 'ipc'],
        serialization: 'advanced',
        env: { ...process.env, VALO_FUZZ_CHILD: '1', ...(this.selfTest ? { VALO_FUZZ_SELF_TEST: '1' } : {}) },
      },
    );
    this.stderr = '';
    child.stderr!.on('data', (b: Buffer) => {
      this.stderr = (this.stderr + b.toString()).slice(-4000);
    });
    return child;
  }

  async run(job: FuzzJob): Promise<FuzzOutcome> {
    const child = this.child;
    const outcome = await new Promise<FuzzOutcome | 'hang' | { code: number | null; signal: string | null }>((res) => {
      const timer = setTimeout(() => finish('hang'), this.timeoutMs);
      const onMessage = (m: FuzzOutcome) => finish(m);
      const onExit = (code: number | null, signal: string | null) => finish({ code, signal });
      function finish(v: FuzzOutcome | 'hang' | { code: number | null; signal: string | null }) {
        clearTimeout(timer);
        child.off('message', onMessage);
        child.off('exit', onExit);
        res(v);
      }
      child.on('message', onMessage);
      child.on('exit', onExit);
      child.send(job);
    });
    if (outcome !== 'hang' && 'verdict' in outcome) return outcome;
    const stderr = this.stderr;
    if (outcome === 'hang') child.kill('SIGKILL');
    this.child = this.spawn();
    if (outcome === 'hang') return { verdict: 'hang', detail: `no answer in ${this.timeoutMs} ms` };
    const last = stderr.trim().split('\n').filter(Boolean).slice(-2).join(' ').slice(0, 200);
    return OUT_OF_MEMORY.test(stderr)
      ? { verdict: 'memory', detail: `the ${MEMORY_CAP / 1024 ** 3} GiB cap stopped it: ${last}` }
      : { verdict: 'crash', detail: `exit ${outcome.code ?? outcome.signal}: ${last}` };
  }

  close(): void {
    this.child.kill('SIGKILL');
  }
}

/** The native side: valo-fuzz-target reads paths on stdin and forks a child for each. */
export class NativeLane {
  private child: ChildProcessWithoutNullStreams;
  private lines: AsyncIterator<string>;
  private dir = join(tmpdir(), `valo-fuzz-${process.pid}-${Date.now()}`);
  private n = 0;
  constructor(binary: string, target: 'fbx' | 'valo' | 'image', timeoutMs: number) {
    mkdirSync(this.dir, { recursive: true });
    this.child = spawn(
      binary,
      ['--target', target, '--timeout-ms', String(timeoutMs), '--memory-mb', String(MEMORY_CAP / 1024 ** 2)],
      { stdio: ['pipe', 'pipe', 'pipe'] },
    );
    this.child.stderr.resume();
    this.lines = createInterface({ input: this.child.stdout })[Symbol.asyncIterator]();
  }

  async run(bytes: Uint8Array, ext: string): Promise<FuzzOutcome> {
    const path = join(this.dir, `m${this.n++ % 64}.${ext}`);
    writeFileSync(path, bytes);
    this.child.stdin.write(`${path}\n`);
    const next = await this.lines.next();
    if (next.done) return { verdict: 'crash', detail: 'valo-fuzz-target itself exited' };
    const [, verdict = 'exception', detail = ''] = next.value.split('\t');
    // Under the release build's address-space limit, running out is a bad_alloc: the cap's finding.
    return verdict === 'exception' && OUT_OF_MEMORY.test(detail) ? { verdict: 'memory', detail } : { verdict, detail };
  }

  close(): void {
    this.child.stdin.end();
    rmSync(this.dir, { recursive: true, force: true });
  }
}
