// Damaged copies of FBX fixtures for the upgrade tests: a few bytes of each base changed at
// random (a fixed seed), each of which must load or fail with a ValoError, never a TypeError.
import { expect } from 'vitest';
import { ValoError } from '../../src/errors';
import { loadFBX } from '../../src/fbx/index';

/** How the mutants ended: loaded, or refused with a typed error. */
export async function loadMutants(
  bases: Uint8Array[],
  seed: number,
  each = 60,
): Promise<{ ok: number; typed: number }> {
  let s = seed;
  const rand = () => (s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32;
  const outcomes = { ok: 0, typed: 0 };
  for (const base of bases)
    for (let i = 0; i < each; i++) {
      const m = base.slice();
      for (let k = 0; k < 1 + Math.floor(rand() * 4); k++) m[Math.floor(rand() * m.length)] = Math.floor(rand() * 256);
      try {
        await loadFBX([{ name: 'mutant.fbx', data: m }], { decodeImages: false });
        outcomes.ok++;
      } catch (e) {
        expect(e, String((e as Error).stack)).toBeInstanceOf(ValoError);
        outcomes.typed++;
      }
    }
  return outcomes;
}
