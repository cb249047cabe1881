// The lint's own check: the layer and cycle rules (.dependency-cruiser.cjs) pass on src/,
// and fail on a tree with an upward import and a runtime cycle in it.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { afterAll, expect, test } from 'vitest';
import { ROOT } from '../native-build';

const CONFIG = join(ROOT, '.dependency-cruiser.cjs');
const CLI = join(ROOT, 'node_modules/dependency-cruiser/bin/dependency-cruise.mjs');
const work = mkdtempSync(join(tmpdir(), 'valo-lint-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

function tree(files: Record<string, string>): string {
  const dir = mkdtempSync(join(work, 'tree-'));
  writeFileSync(
    join(dir, 'tsconfig.json'),
    JSON.stringify({
      compilerOptions: {
        module: 'ESNext',
        moduleResolution: 'Bundler',
        allowImportingTsExtensions: true,
        noEmit: true,
      },
    }),
  );
  for (const [path, text] of Object.entries(files)) {
    mkdirSync(dirname(join(dir, path)), { recursive: true });
    writeFileSync(join(dir, path), text);
  }
  return dir;
}

test('src/ keeps its layers and has no runtime cycle', () => {
  const out = execFileSync(process.execPath, [CLI, 'src', '--config', CONFIG], { cwd: ROOT, encoding: 'utf8' });
  expect(out).toMatch(/no dependency violations found/);
}, 120_000);

test('an upward import and a runtime cycle fail the lint, each named by its rule', () => {
  const dir = tree({
    'src/errors.ts': 'export const E = 1;\n',
    // gl reaching up into render: the layer rule.
    'src/gl/program.ts': "import { draw } from '../render/renderer.js';\nexport const p = draw;\n",
    'src/render/renderer.ts': "import { E } from '../errors.js';\nexport const draw = E;\n",
    // Two scene modules using each other's values: a runtime cycle.
    'src/scene/mesh.ts': "import { node } from './node.js';\nexport const mesh = () => node;\n",
    'src/scene/node.ts': "import { mesh } from './mesh.js';\nexport const node = () => mesh;\n",
    // A type-only back-reference is allowed.
    'src/scene/a.ts': "import type { B } from './b.js';\nexport interface A { b?: B }\n",
    'src/scene/b.ts': "import type { A } from './a.js';\nexport interface B { a?: A }\n",
  });
  const r = spawnSync(process.execPath, [CLI, 'src', '--config', CONFIG], { cwd: dir, encoding: 'utf8' });
  expect(r.status).not.toBe(0);
  expect(r.stdout).toMatch(/error layer-gl: src\/gl\/program\.ts → src\/render\/renderer\.ts/);
  expect(r.stdout).toMatch(/error no-circular: src\/scene\/(mesh|node)\.ts/);
  expect(r.stdout).not.toMatch(/src\/scene\/a\.ts/);
  expect(r.stdout).toMatch(/2 dependency violations/);
}, 120_000);
