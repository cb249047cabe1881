// One rule for file access (docs/reliability.md, "Files outside the model's folder"): a
// texture resolves only to a regular file inside the model's folder once links are resolved,
// in the Node resolver and in the screenshot server, which is also a capability (a random id
// per folder, the bound Host only). The server is probed from another process, as a local
// attacker would, while renders through it still find their textures.
import { describe, expect, test } from 'vitest';
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import {
  copyFileSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  rmSync,
  symlinkSync,
  writeFileSync,
  accessSync,
  constants,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './screenshot-harness.ts';
import { PageServer } from '../../src/testing/page-server';
import { RenderSession } from '../../src/testing/session';
import { diskResolver, TEXTURE_FOLDER_RULE } from '../../src/node/files';
import { loadFile } from '../../src/node/load-file';
import { buildFBX, boxMesh } from '../../src/fbx/fbx-build';

const DEFAULT = join(ROOT, 'public/default/valo-default.fbx');
const CRATE = join(ROOT, 'public/default/crate.tga');

/** A site: a model folder with its texture, a folder beside it with a secret, and ways out of the model's folder. */
function site() {
  const top = mkdtempSync(join(tmpdir(), 'valo-access-'));
  const model = join(top, 'model');
  mkdirSync(join(model, 'textures'), { recursive: true });
  mkdirSync(join(top, 'secret'));
  copyFileSync(DEFAULT, join(model, 'hero.fbx'));
  copyFileSync(CRATE, join(model, 'crate.tga'));
  copyFileSync(CRATE, join(top, 'secret', 'private.tga'));
  symlinkSync(join(top, 'secret', 'private.tga'), join(model, 'link.tga'));
  symlinkSync(join(top, 'secret'), join(model, 'linkdir'));
  return { top, model };
}

/** GET requests from another process: each [path, host] answered with its status. */
async function probe(port: number, requests: [string, string][]): Promise<number[]> {
  const script = `
    const http = require('node:http');
    const reqs = JSON.parse(process.argv[1]);
    (async () => {
      const out = [];
      for (const [path, host] of reqs)
        out.push(await new Promise((r) => {
          const q = http.request({ host: '127.0.0.1', port: ${port}, path, headers: { host } }, (res) => { res.resume(); r(res.statusCode); });
          q.on('error', () => r(-1));
          q.end();
        }));
      console.log(JSON.stringify(out));
    })();`;
  // Asynchronously: the server answers from this process's event loop.
  const { stdout } = await promisify(execFile)(process.execPath, ['-e', script, JSON.stringify(requests)], {
    timeout: 60_000,
  });
  return JSON.parse(stdout);
}

describe('one rule for file access', () => {
  test("the Node resolver reads only regular files inside the model's folder", async () => {
    const { model } = site();
    const read = diskResolver(join(model, 'hero.fbx'));
    expect(await read('crate.tga')).not.toBeNull();
    expect(await read('CRATE.TGA')).not.toBeNull(); // by name, case-insensitively
    for (const p of [
      '../secret/private.tga',
      'link.tga',
      'linkdir/private.tga',
      join(model, '..', 'secret/private.tga'),
    ])
      await expect(read(p), p).rejects.toMatchObject({ code: 'FBX_TEXTURE_REFUSED' });
    // A folder of the texture's name is skipped, not read (it was EISDIR, FBX_INTERNAL).
    expect(await read('textures')).toBeNull();
  });

  test('a model whose textures lead out of its folder loads with checkers and warnings that name the path and the rule', async () => {
    const { model } = site();
    const out = join(model, 'escape.fbx');
    writeFileSync(
      out,
      buildFBX({
        materials: [
          { name: 'up', diffuse: [1, 1, 1], diffuseMap: { path: '../secret/private.tga' } },
          { name: 'folder', diffuse: [1, 1, 1], diffuseMap: { path: 'textures' } },
        ],
        nodes: [
          { name: 'a', mesh: boxMesh(), materials: ['up'] },
          { name: 'b', mesh: boxMesh(), materials: ['folder'], translation: [2, 0, 0] },
        ],
      }),
    );
    const r = await loadFile(out);
    const refused = r.diagnostics.entries.filter((e) => e.code === 'FBX_TEXTURE_REFUSED');
    expect(refused.map((e) => e.message)).toEqual([
      expect.stringContaining(`../secret/private.tga was not read: ${TEXTURE_FOLDER_RULE}`),
    ]);
    expect(r.files[0]!.textures.map((t) => t.status)).toEqual(['missing', 'missing']);
    // The same through the built command, whose parser (dist/fbx-parser.js) holds its own
    // classes: the refusal is a warning there too, not the load's failure.
    const cli = await promisify(execFile)(process.execPath, [join(ROOT, 'dist/cli.js'), 'inspect', out], {
      timeout: 60_000,
    });
    expect(cli.stdout).toContain(
      `FBX_TEXTURE_REFUSED: private.tga: ../secret/private.tga was not read: ${TEXTURE_FOLDER_RULE}`,
    );
  });

  test('the screenshot server: no id, a wrong Host, .., an encoded .., a link out and a folder are refused; renders find their textures', async () => {
    const { model } = site();
    const server = await PageServer.start();
    try {
      const port = Number(new URL(server.url).port);
      const host = `127.0.0.1:${port}`;
      const prefix = server.serveModel(join(model, 'hero.fbx')).replace(/\/hero\.fbx$/, '');
      expect(prefix).toMatch(/^\/__valo\/files\/[0-9a-f]{32}$/); // 128 bits
      const statuses = await probe(port, [
        [`${prefix}/crate.tga`, host],
        [`${prefix}/hero.fbx`, host],
        ['/', host],
        [`${prefix}/crate.tga`, `evil.example:${port}`],
        [`${prefix}/crate.tga`, `localhost:${port}`],
        ['/', `evil.example:${port}`],
        ['/__valo/files/0/crate.tga', host],
        [`/__valo/files/${'0'.repeat(32)}/crate.tga`, host],
        [`${prefix}/../secret/private.tga`, host],
        [`${prefix}/%2e%2e/secret/private.tga`, host],
        [`${prefix}/%2e%2e%2fsecret%2fprivate.tga`, host],
        [`${prefix}/..%5csecret%5cprivate.tga`, host],
        [`${prefix}/link.tga`, host],
        [`${prefix}/linkdir/private.tga`, host],
        [`${prefix}/textures`, host],
        [`${prefix}/%00`, host],
        ['/../../../../etc/passwd', host],
        ['/%2e%2e/%2e%2e/etc/passwd', host],
      ]);
      expect(statuses.slice(0, 3)).toEqual([200, 200, 200]);
      expect(statuses.slice(3)).toEqual(statuses.slice(3).map(() => 404));
    } finally {
      await server.close();
    }
    // Renders through the same server still find the texture beside the model: the crate
    // drawn from the copy is the crate drawn from the repository's own default scene.
    const session = await RenderSession.start();
    try {
      const job = { width: 160, height: 120, mode: 'unlit' };
      const here = await session.render({ ...job, paths: [join(model, 'hero.fbx')] });
      const there = await session.render({ ...job, paths: [DEFAULT] });
      expect(here.equals(there)).toBe(true);
    } finally {
      await session.close();
    }
  }, 180_000);

  let rootWritable = true;
  try {
    accessSync('/', constants.W_OK);
  } catch {
    rootWritable = false;
  }
  // A model at the filesystem root (docker run … valo render /m.fbx) needs a writable /: a
  // container's root user, as in CI, has one.
  test.skipIf(!rootWritable)(
    'a model at the filesystem root shares only itself and the textures it names',
    async () => {
      const id = Math.random().toString(36).slice(2);
      const [model, texture, other] = [`/valo-probe-${id}.fbx`, `/valo-probe-${id}.tga`, `/valo-probe-${id}.txt`];
      const build = (path: string) =>
        buildFBX({
          materials: [{ name: 'm', diffuse: [1, 1, 1], diffuseMap: { path } }],
          nodes: [{ name: 'box', mesh: boxMesh(), materials: ['m'] }],
        });
      writeFileSync(model, build(texture.slice(1)));
      copyFileSync(CRATE, texture);
      writeFileSync(other, 'not named by the model');
      const server = await PageServer.start();
      try {
        const port = Number(new URL(server.url).port);
        const host = `127.0.0.1:${port}`;
        const prefix = server.serveModel(model).replace(/\/[^/]+$/, '');
        expect(
          await probe(port, [
            [`${prefix}${model}`, host],
            [`${prefix}${texture}`, host],
            [`${prefix}${other}`, host],
            [`${prefix}/etc/passwd`, host],
            [`${prefix}/etc/hostname`, host],
          ]),
        ).toEqual([200, 200, 404, 404, 404]);
      } finally {
        await server.close();
        // The same model drawn from a folder of its own: the texture is found at the root too.
        const dir = mkdtempSync(join(tmpdir(), 'valo-root-'));
        writeFileSync(join(dir, 'm.fbx'), build(texture.slice(1)));
        copyFileSync(CRATE, join(dir, texture.slice(1)));
        const session = await RenderSession.start();
        try {
          const job = { width: 160, height: 120, mode: 'unlit' };
          const atRoot = await session.render({ ...job, paths: [model] });
          const inFolder = await session.render({ ...job, paths: [join(dir, 'm.fbx')] });
          expect(atRoot.equals(inFolder)).toBe(true);
        } finally {
          await session.close();
          for (const f of [model, texture, other]) rmSync(f, { force: true });
        }
      }
    },
    180_000,
  );
});
