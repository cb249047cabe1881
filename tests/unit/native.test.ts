import { expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const run = (cmd: string, args: string[]) => spawnSync(cmd, args, { cwd: root, encoding: 'utf8', timeout: 600_000 });

// The C++ twin builds with CMake and runs its GoogleTest suite on a surfaceless EGL context.
test('the C++ twin builds and its ctest suite passes', () => {
  const configure = run('cmake', ['-S', 'native', '-B', 'build/native', '-DCMAKE_BUILD_TYPE=Release']);
  expect(configure.status, configure.stderr + configure.stdout).toBe(0);
  const build = run('cmake', ['--build', 'build/native', '-j2']);
  expect(build.status, build.stderr + build.stdout.slice(-4000)).toBe(0);
  const ctest = run('ctest', ['--test-dir', 'build/native', '--output-on-failure']);
  process.stdout.write(ctest.stdout.split('\n').filter((l) => /tests passed|Test #/.test(l)).join('\n') + '\n');
  expect(ctest.status, ctest.stdout.slice(-4000)).toBe(0);
  expect(ctest.stdout).toMatch(/100% tests passed, 0 tests failed out of \d+/);
}, 600_000);
