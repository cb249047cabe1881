import { describe, expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

// The documentation: README.md is the front door, docs/ has the rest, and the API reference
// is TypeDoc's (typedoc.json, `npm run docs`).
const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const PAGES = [
  'README.md',
  ...readdirSync(join(ROOT, 'docs'))
    .filter((f) => f.endsWith('.md'))
    .map((f) => `docs/${f}`),
];

/** Markdown with its fenced code blocks and inline code spans blanked out, so their text is not read as links. */
function prose(md: string): string {
  return md.replace(/^(```|~~~)[^\n]*\n[\s\S]*?^\1[^\n]*$/gm, '').replace(/`[^`\n]*`/g, '');
}

/** The link targets of a Markdown page: inline links and images, reference definitions, HTML src and href. */
function linkTargets(md: string): string[] {
  const text = prose(md);
  const out: string[] = [];
  for (const m of text.matchAll(/!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)/g)) out.push(m[1]!);
  for (const m of text.matchAll(/^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)/gm)) out.push(m[1]!);
  for (const m of text.matchAll(/<(?:img|a)\b[^>]*?\b(?:src|href)="([^"]+)"/g)) out.push(m[1]!);
  return out;
}

/** GitHub's anchor for each heading of a page (github-slugger's rule), and explicit HTML ids. */
function anchors(md: string): Set<string> {
  const seen = new Map<string, number>();
  const out = new Set<string>();
  const text = md.replace(/^(```|~~~)[^\n]*\n[\s\S]*?^\1[^\n]*$/gm, '');
  for (const m of text.matchAll(/^#{1,6}\s+(.+?)\s*#*\s*$/gm)) {
    const base = m[1]!
      .replace(/\[([^\]]*)\]\([^)]*\)/g, '$1')
      .toLowerCase()
      .replace(/[^\p{L}\p{M}\p{N}\p{Pc} -]/gu, '')
      .replace(/ /g, '-');
    const n = seen.get(base) ?? 0;
    seen.set(base, n + 1);
    out.add(n ? `${base}-${n}` : base);
  }
  for (const m of text.matchAll(/<[a-z]+\b[^>]*?\b(?:id|name)="([^"]+)"/g)) out.add(m[1]!);
  return out;
}

describe('the README and docs/', () => {
  test('the README is a front door: at most 200 lines', () => {
    const lines = readFileSync(join(ROOT, 'README.md'), 'utf8').replace(/\n$/, '').split('\n').length;
    expect(lines).toBeLessThanOrEqual(200);
  });

  test.each(PAGES)('every relative link in %s reaches a file, and a heading where it names one', (page) => {
    const md = readFileSync(join(ROOT, page), 'utf8');
    const broken: string[] = [];
    for (const target of linkTargets(md)) {
      if (/^[a-z][a-z0-9+.-]*:/i.test(target)) {
        // Absolute URLs are not checked here; file: URLs and the like have no place in the docs.
        if (!/^(https?|mailto):/i.test(target)) broken.push(`${target} (use a relative link)`);
        continue;
      }
      if (target.startsWith('/')) {
        broken.push(`${target} (use a relative link)`);
        continue;
      }
      const [path, fragment] = target.split('#') as [string, string | undefined];
      const file = path ? resolve(dirname(join(ROOT, page)), decodeURIComponent(path)) : join(ROOT, page);
      const rel = relative(ROOT, file);
      if (rel.startsWith('..')) {
        broken.push(`${target} (outside the repository)`);
        continue;
      }
      if (!existsSync(file)) {
        broken.push(`${target} (no ${rel})`);
        continue;
      }
      if (
        fragment &&
        statSync(file).isFile() &&
        file.endsWith('.md') &&
        !anchors(readFileSync(file, 'utf8')).has(decodeURIComponent(fragment))
      ) {
        broken.push(`${target} (no heading #${fragment} in ${rel})`);
      }
    }
    expect(broken, `broken links in ${page}`).toEqual([]);
  });

  test('the link reader finds links, images and anchors, and skips code', () => {
    const md =
      '# A `b` (c/)\n[x](a.md#d) ![y](p.png "t") `[no](z.md)`\n```\n[no](q.md)\n# no\n```\n[r]: ../s.md\n<img src="i.png">\n## A `b` (c/)\n';
    expect(linkTargets(md)).toEqual(['a.md#d', 'p.png', '../s.md', 'i.png']);
    expect([...anchors(md)]).toEqual(['a-b-c', 'a-b-c-1']);
  });
});

describe('the API reference', () => {
  test('TypeDoc builds it from typedoc.json with no warning', () => {
    // The same run as `npm run docs`, into a folder of its own so build/api is left alone.
    const out = mkdtempSync(join(tmpdir(), 'valo-typedoc-'));
    try {
      const r = spawnSync(process.execPath, [join(ROOT, 'node_modules/typedoc/bin/typedoc'), '--out', out], {
        cwd: ROOT,
        encoding: 'utf8',
        timeout: 170_000,
      });
      const log = `${r.stdout}\n${r.stderr}`;
      expect(log, log).not.toMatch(/\[(warning|error)\]/);
      expect(r.status, log).toBe(0);
      expect(existsSync(join(out, 'index.html'))).toBe(true);
      // One module a package entry point, each with its own pages.
      const classes = readdirSync(join(out, 'classes'));
      for (const page of ['valo.Renderer.html', 'valo_fbx.FBXLoadError.html', 'valo_testing.RenderSession.html'])
        expect(classes, page).toContain(page);
    } finally {
      rmSync(out, { recursive: true, force: true });
    }
  }, 180_000);
});
