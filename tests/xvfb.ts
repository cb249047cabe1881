// vitest's global set-up for the node project: an X display for headless-gl (valo/node and
// the GL-layer tests), started here when none is set, so `npm test` and a single
// `npx vitest run --project node FILE` both have one. Xvfb comes from scripts/setup.sh.
import { spawn, type ChildProcess } from 'node:child_process';

let xvfb: ChildProcess | null = null;

export async function setup(): Promise<void> {
  if (process.env.DISPLAY) return;
  // -displayfd: Xvfb picks a free display and writes its number once it accepts clients.
  const child = spawn('Xvfb', ['-displayfd', '3', '-screen', '0', '1280x1024x24', '-nolisten', 'tcp'], {
    stdio: ['ignore', 'ignore', 'pipe', 'pipe'],
  });
  const display = await new Promise<string | null>((resolve) => {
    let out = '';
    child.stdio[3]!.on('data', (d: Buffer) => {
      out += d.toString();
      if (out.includes('\n')) resolve(out.trim());
    });
    child.on('error', () => resolve(null));
    child.on('exit', () => resolve(null));
  });
  if (!display) {
    console.warn(
      'tests/xvfb.ts: Xvfb did not start (bash scripts/setup.sh test installs it); headless-gl tests will say so',
    );
    return;
  }
  xvfb = child;
  process.env.DISPLAY = `:${display}`;
}

export async function teardown(): Promise<void> {
  xvfb?.kill();
  xvfb = null;
}
