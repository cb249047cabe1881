// The built viewer page (dist/web) and the user's files on a loopback address. Each folder a
// model comes from is served under a prefix of its own, so textures beside the model resolve
// as they would on a web server.
import { createServer, type Server } from 'node:http';
import { existsSync, statSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { AddressInfo } from 'node:net';
import { ValoError } from '../errors.js';

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
};

/** dist/web: beside the compiled module in the package, or built in this repository. */
export function viewerRoot(): string {
  for (const rel of ['./web/', '../../dist/web/']) {
    const dir = fileURLToPath(new URL(rel, import.meta.url));
    if (existsSync(join(dir, 'index.html'))) return dir.replace(/[\\/]$/, '');
  }
  throw new ValoError('VIEWER_MISSING', "valo's built viewer page (dist/web) is missing; run npm run build.");
}

/** A file of `dir` for a URL path, or null where the path leaves it or names no file. */
function within(dir: string, urlPath: string): string | null {
  let path: string;
  try {
    path = normalize(join(dir, decodeURIComponent(urlPath.split('?')[0]!)));
  } catch {
    return null;
  }
  if (!path.startsWith(dir + sep)) return null;
  return existsSync(path) && statSync(path).isFile() ? path : null;
}

export class PageServer {
  private readonly dirs: string[] = [];
  private constructor(
    private readonly server: Server,
    readonly url: string,
  ) {}

  static async start(root = viewerRoot()): Promise<PageServer> {
    let self: PageServer | undefined;
    const server = createServer(async (req, res) => {
      const url = req.url ?? '/';
      const m = /^\/__valo\/files\/(\d+)(\/.*)$/.exec(url);
      const dir = m ? self?.dirs[Number(m[1])] : root;
      const path = dir ? within(dir, m ? m[2]! : url === '/' || url.startsWith('/?') ? '/index.html' : url) : null;
      if (!path) {
        res.writeHead(404);
        res.end();
        return;
      }
      const body = await readFile(path).catch(() => null);
      if (!body) {
        res.writeHead(404);
        res.end();
        return;
      }
      res.writeHead(200, { 'content-type': TYPES[extname(path).toLowerCase()] ?? 'application/octet-stream' });
      res.end(body);
    });
    await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
    const { port } = server.address() as AddressInfo;
    self = new PageServer(server, `http://127.0.0.1:${port}/`);
    return self;
  }

  /** The URL path under which the page reads a folder's files. */
  serve(dir: string): string {
    const clean = normalize(dir).replace(/[\\/]$/, '');
    let i = this.dirs.indexOf(clean);
    if (i < 0) i = this.dirs.push(clean) - 1;
    return `/__valo/files/${i}`;
  }

  close(): Promise<void> {
    this.server.closeAllConnections();
    return new Promise((r) => this.server.close(() => r()));
  }
}
