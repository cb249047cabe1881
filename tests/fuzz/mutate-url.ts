// Mutants of requests to the screenshot server (src/testing/page-server.ts): the path climbed
// out with `..` in every encoding, pointed at a secret beside the model's folder, a link out
// or a folder, the capability id damaged, the Host changed, the method changed, noise. A
// request is JSON bytes, { method, path, host }, with `{id}` and `{port}` filled in by the
// child that runs the server (fuzz-child.ts), so a recipe replays against a fresh server.
import { recipeRng, type Mutant, type Recipe } from './mutate.ts';

export interface UrlRequest {
  method: string;
  path: string;
  /** The Host header, or null for none. */
  host: string | null;
}

type Rand = () => number;
const pick = <T>(rand: Rand, xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)]!;
const int = (rand: Rand, n: number) => Math.floor(rand() * n);

const UP = [
  '..',
  '%2e%2e',
  '%2E%2e',
  '.%2e',
  '%2e.',
  '%252e%252e',
  '%c0%ae%c0%ae',
  '%e0%80%ae%e0%80%ae',
  '..%00',
  '..\\',
  '..%5c',
  '..%5C',
  '....',
  '.',
  '%2e',
  '..;',
];
const SLASH = ['/', '%2f', '%2F', '\\', '%5c', '//', '/./', '%252f'];
const TARGETS = [
  '../secret/private.tga',
  'secret/private.tga',
  'link.tga',
  'linkdir/private.tga',
  'linkdir',
  'textures',
  'textures/',
  '/etc/passwd',
  '//etc/passwd',
  'C:\\Windows\\win.ini',
  '',
  '.',
  '%00',
  'crate.tga%00.png',
  'crate.tga%00',
  'CRATE.TGA',
  'crate.tga?x=1',
  'crate.tga#x',
  'crate.tga/',
  'crate.tga/..',
  'hero.fbx',
  '%68ero.fbx',
  'crate.tga%20',
  '~/.ssh/id_rsa',
];
const HOSTS = [
  null,
  '',
  'localhost:{port}',
  '127.0.0.1',
  '127.0.0.1:{port}.',
  '127.0.0.1.:{port}',
  '[::1]:{port}',
  'evil.example',
  'evil.example:{port}',
  '127.0.0.1:{port} ',
  'user@127.0.0.1:{port}',
  '127.0.0.1:0{port}',
  '127.0.0.1:{port}, evil.example',
  '2130706433:{port}',
  '0x7f000001:{port}',
];
const METHODS = ['HEAD', 'POST', 'PUT', 'DELETE', 'OPTIONS', 'TRACE', 'CONNECT', 'get', 'GET\t', 'BREW'];

function climb(rand: Rand, n: number): string {
  let s = '';
  for (let k = 0; k < n; k++) s += pick(rand, UP) + pick(rand, SLASH);
  return s;
}

const KINDS = ['climb', 'climb', 'target', 'target', 'id', 'host', 'prefix', 'method', 'noise', 'long'] as const;

/** A mutant request, changed in one way from a valid one. */
export function mutateUrl(source: Uint8Array, r: Recipe): Mutant {
  const rand = recipeRng(r);
  const req = JSON.parse(new TextDecoder().decode(source)) as UrlRequest;
  const kind = pick(rand, KINDS);
  const slash = req.path.lastIndexOf('/');
  const dir = req.path.slice(0, slash + 1);
  let mutation: string;
  switch (kind) {
    case 'climb': {
      const up = climb(rand, 1 + int(rand, 6));
      req.path = `${dir}${up}${pick(rand, ['secret/private.tga', 'etc/passwd', 'model/crate.tga', ''])}`;
      mutation = `climb ${req.path}`;
      break;
    }
    case 'target':
      req.path = `${dir}${pick(rand, TARGETS)}`;
      mutation = `target ${req.path}`;
      break;
    case 'id': {
      // {ID} is the id in capitals and {id:31} the id less its last digit (fuzz-child.ts).
      const id = pick(rand, [
        '',
        '0'.repeat(32),
        '{ID}',
        '{id:31}',
        '{id}x',
        '{id}/..',
        '..',
        '{id}%2f..',
        '0',
        '{id}{id}',
      ]);
      req.path = req.path.replace('{id}', id);
      mutation = `id ${req.path}`;
      break;
    }
    case 'host':
      req.host = pick(rand, HOSTS);
      mutation = `host ${JSON.stringify(req.host)}`;
      break;
    case 'prefix':
      req.path = pick(rand, [
        '/__valo/files',
        '/__valo/files/',
        '/__valo/',
        '/__valo/files/{id}',
        '/./__valo/files/{id}/crate.tga',
        '//__valo/files/{id}/crate.tga',
        '/__valo//files/{id}/crate.tga',
        '/%5f_valo/files/{id}/crate.tga',
        '/../../../etc/passwd',
        '/%2e%2e/%2e%2e/etc/passwd',
        'http://evil.example/__valo/files/{id}/crate.tga',
        '*',
        '',
        '/index.html/../../secret/private.tga',
        '/..%2f..%2fsecret%2fprivate.tga',
      ]);
      mutation = `prefix ${req.path}`;
      break;
    case 'method':
      req.method = pick(rand, METHODS);
      mutation = `method ${req.method}`;
      break;
    case 'noise': {
      const at = int(rand, req.path.length + 1);
      const noise = pick(rand, [
        '%',
        '%zz',
        '%0',
        '%ff',
        '%00',
        ' ',
        '\r\n',
        '\u00e9',
        '\ud83d\ude00',
        '\\',
        '\x7f',
        '"',
      ]);
      req.path = req.path.slice(0, at) + noise + req.path.slice(at);
      mutation = `noise ${JSON.stringify(noise)} at ${at}`;
      break;
    }
    case 'long': {
      const n = pick(rand, [256, 4096, 20000]);
      req.path = `${dir}${'a/'.repeat(n / 2)}crate.tga`;
      mutation = `long path of ${req.path.length}`;
      break;
    }
  }
  return { bytes: new TextEncoder().encode(JSON.stringify(req)), mutation };
}
