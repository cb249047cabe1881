import { afterEach, describe, expect, test } from 'vitest';
import { chmodSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromiumArgs, findChromium } from '../../src/testing/chromium.ts';

const saved = { VALO_CHROMIUM: process.env.VALO_CHROMIUM, PATH: process.env.PATH };
afterEach(() => {
  for (const [k, v] of Object.entries(saved)) v === undefined ? delete process.env[k] : (process.env[k] = v);
});

describe('finding Chromium', () => {
  test('VALO_CHROMIUM comes first, and a wrong one is named', async () => {
    process.env.VALO_CHROMIUM = '/no/such/chrome';
    await expect(findChromium()).rejects.toMatchObject({
      code: 'BROWSER_NOT_FOUND',
      message: /VALO_CHROMIUM=\/no\/such\/chrome/,
    });
    const fake = join(mkdtempSync(join(tmpdir(), 'valo-chrome-')), 'my-chrome');
    writeFileSync(fake, '');
    process.env.VALO_CHROMIUM = fake;
    expect(await findChromium()).toBe(fake);
  });

  test('then a Chrome or Chromium on the PATH, before the usual places', async () => {
    delete process.env.VALO_CHROMIUM;
    const dir = mkdtempSync(join(tmpdir(), 'valo-path-'));
    writeFileSync(join(dir, 'google-chrome'), '#!/bin/sh\n');
    chmodSync(join(dir, 'google-chrome'), 0o755);
    process.env.PATH = dir;
    expect(await findChromium()).toBe(join(dir, 'google-chrome'));
  });

  test('SwiftShader by default; --gpu leaves it out', () => {
    expect(chromiumArgs()).toContain('--use-angle=swiftshader');
    expect(chromiumArgs(true)).not.toContain('--use-angle=swiftshader');
    expect(chromiumArgs(true)).toContain('--ignore-gpu-blocklist');
  });
});
