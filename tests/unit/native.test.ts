import { expect, test } from 'vitest';
import { buildNative, run } from '../native-build';

// The C++ twin builds with CMake and runs its GoogleTest suite on a surfaceless EGL context.
test('the C++ twin builds and its ctest suite passes', () => {
  buildNative();
  const ctest = run('ctest', ['--test-dir', 'build/native', '--output-on-failure']);
  process.stdout.write(
    ctest.stdout
      .split('\n')
      .filter((l) => /tests passed|Test #/.test(l))
      .join('\n') + '\n',
  );
  expect(ctest.status, ctest.stdout.slice(-4000)).toBe(0);
  expect(ctest.stdout).toMatch(/100% tests passed, 0 tests failed out of \d+/);
}, 600_000);
