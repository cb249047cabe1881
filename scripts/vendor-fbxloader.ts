// Writes src/fbx/third_party/FBXLoader.js: three.js's FBXLoader as installed, with two
// changes, so the preflight can hand FBXLoader a tree it has already read instead of
// writing it out as bytes for FBXLoader to parse again (src/fbx/loader-tree.ts):
// - FBXLoader.parse also takes an FBXTree, which it parses as it parses its own;
// - FBXTree and BinaryParser are exported (BinaryParser for the tests that hold valo's
//   tree to the one FBXLoader reads from bytes).
// Its imports are made package paths. Run it after updating three:
//   npx tsx scripts/vendor-fbxloader.ts
// tests/unit/vendored-fbxloader.test.ts fails while the copy differs from what this writes.
import { readFileSync, realpathSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const VENDORED = join(root, 'src/fbx/third_party/FBXLoader.js');
/** three.js's licence, which travels with the copy. */
export const LICENCE = join(root, 'src/fbx/third_party/LICENSE-three.txt');

function replaceOnce(text: string, from: string, to: string): string {
  const at = text.indexOf(from);
  if (at < 0 || text.indexOf(from, at + 1) >= 0)
    throw new Error(`vendor-fbxloader: FBXLoader.js no longer has exactly one "${from}"; update the patch`);
  return text.slice(0, at) + to + text.slice(at + from.length);
}

/** The vendored file's text, from the three installed in node_modules. */
export function vendoredFBXLoader(): string {
  const threeDir = join(root, 'node_modules/three');
  const version = (JSON.parse(readFileSync(join(threeDir, 'package.json'), 'utf8')) as { version: string }).version;
  let text = readFileSync(join(threeDir, 'examples/jsm/loaders/FBXLoader.js'), 'utf8');
  text = replaceOnce(text, "from '../libs/fflate.module.js'", "from 'three/examples/jsm/libs/fflate.module.js'");
  text = replaceOnce(text, "from '../curves/NURBSCurve.js'", "from 'three/examples/jsm/curves/NURBSCurve.js'");
  text = replaceOnce(
    text,
    '\t\tif ( isFbxFormatBinary( FBXBuffer ) ) {',
    '\t\tif ( FBXBuffer instanceof FBXTree ) { // valo\n\n\t\t\tfbxTree = FBXBuffer;\n\n\t\t} else if ( isFbxFormatBinary( FBXBuffer ) ) {',
  );
  text = replaceOnce(
    text,
    'export { FBXLoader };',
    'export { FBXLoader, FBXTree, BinaryParser }; // valo: FBXTree, BinaryParser',
  );
  return `// three.js ${version}, examples/jsm/loaders/FBXLoader.js (MIT licence: LICENSE-three.txt here), as
// scripts/vendor-fbxloader.ts writes it: do not edit. valo's changes are marked "valo".
${text}`;
}

if (process.argv[1] && realpathSync(fileURLToPath(import.meta.url)) === realpathSync(process.argv[1])) {
  writeFileSync(VENDORED, vendoredFBXLoader());
  writeFileSync(LICENCE, readFileSync(join(root, 'node_modules/three/LICENSE'), 'utf8'));
  console.log(`wrote ${VENDORED}`);
}
