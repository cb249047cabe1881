// src/fbx/third_party/FBXLoader.js is three's FBXLoader as scripts/vendor-fbxloader.ts writes
// it from the three installed: after an update of three, run the script again.
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import { LICENCE, VENDORED, vendoredFBXLoader } from '../../scripts/vendor-fbxloader';

test('the vendored FBXLoader is the installed one with valo’s marked changes', () => {
  const want = vendoredFBXLoader();
  expect(readFileSync(VENDORED, 'utf8') === want, 'run: npx tsx scripts/vendor-fbxloader.ts').toBe(true);
  expect(readFileSync(LICENCE, 'utf8')).toBe(
    readFileSync(new URL('../../node_modules/three/LICENSE', import.meta.url), 'utf8'),
  );
  // The two changes, each marked once: a patch applied twice would show.
  expect(want.match(/\/\/ valo/g)?.length).toBe(2);
});
