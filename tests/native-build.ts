// Builds the C++ twin (CMake, into build/native) for the tests that run it. Repeated calls
// are cheap: CMake rebuilds only what changed.
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('..', import.meta.url));
export const NATIVE_BUILD = join(ROOT, 'build/native');
export const NATIVE_RENDER = join(NATIVE_BUILD, 'valo-native-render');

export const run = (cmd: string, args: string[], timeout = 600_000) =>
  spawnSync(cmd, args, { cwd: ROOT, encoding: 'utf8', timeout });

/** Configures and builds; throws with the compiler's output on failure. */
export function buildNative(): void {
  const configure = run('cmake', ['-S', 'native', '-B', 'build/native', '-DCMAKE_BUILD_TYPE=Release']);
  if (configure.status !== 0) throw new Error(`cmake configure failed:\n${configure.stderr}${configure.stdout}`);
  const build = run('cmake', ['--build', 'build/native', '-j2']);
  if (build.status !== 0) throw new Error(`cmake build failed:\n${build.stderr}${build.stdout.slice(-4000)}`);
}

export const NATIVE_SANITIZED = join(ROOT, 'build/native-asan');

/**
 * The twin built with AddressSanitizer and UBSan (VALO_SANITIZE=ON): `targets` only (the fuzz
 * harness needs valo-fuzz-target alone), or every target, for its ctest run.
 */
export function buildNativeSanitized(targets: string[] = []): string {
  const configure = run(
    'cmake',
    ['-S', 'native', '-B', 'build/native-asan', '-DCMAKE_BUILD_TYPE=RelWithDebInfo', '-DVALO_SANITIZE=ON'],
    900_000,
  );
  if (configure.status !== 0)
    throw new Error(`cmake configure (sanitizers) failed:\n${configure.stderr}${configure.stdout}`);
  const build = run(
    'cmake',
    ['--build', 'build/native-asan', '-j2', ...(targets.length ? ['--target', ...targets] : [])],
    1_800_000,
  );
  if (build.status !== 0)
    throw new Error(`cmake build (sanitizers) failed:\n${build.stderr}${build.stdout.slice(-4000)}`);
  return NATIVE_SANITIZED;
}
