import { hasCode } from '../errors.js';
import type { ImageSource, RawImage } from '../gl/image-source.js';
import { decodeImage } from '../image/decode.js';
import { checkImageSize } from '../image/image-size.js';
import { DEFAULT_LIMITS, within, type Limits } from '../limits.js';
import { TextureSource } from '../scene/material.js';
import type { Diagnostics } from './diagnostics.js';
import type { TextureRequest } from './convert-context.js';
import { baseName } from './preflight.js';

export type TextureStatus = 'embedded' | 'resolved' | 'missing';

export interface TextureReport {
  name: string;
  status: TextureStatus;
  /** Where it was found, or every place that was tried. */
  from?: string;
  tried: string[];
}

export interface TextureResolver {
  /** Files the user gave alongside the model (dropped, picked or zipped), by lower-case base name. */
  files: Map<string, Uint8Array>;
  /** Images embedded in the FBX, by lower-case base name. */
  embedded: Map<string, Uint8Array>;
  /** Blobs FBXLoader made for embedded images, by the URL it handed us. */
  blobs: Map<string, Blob>;
  /** Relative URLs are fetched from here, and only on its own origin. */
  baseUrl?: string;
  /** Node callers: look a name up on disk (next to the model). */
  resolveFile?: (path: string) => Promise<Uint8Array | null>;
  decode: boolean;
  /** Replaces the browser decoder (Node has none). */
  decoder?: (bytes: Uint8Array, name: string, limits?: Limits) => Promise<ImageSource>;
  /** The load's budgets: each image's declared size is held to them before it is decoded. */
  limits?: Limits;
  /** Decoded bytes so far, across the load's textures (limits.textureBytes). */
  decodedBytes?: number;
}

/** A magenta checker: unmistakably a missing texture, and still shows the UV layout. */
export function missingTexture(): RawImage {
  const size = 64;
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++)
      data.set(((x >> 3) + (y >> 3)) % 2 ? [255, 0, 220, 255] : [40, 40, 40, 255], (y * size + x) * 4);
  return { width: size, height: size, data };
}

const LINEAR_SLOTS = new Set(['normal', 'bump', 'opacity']);

function dataUrlBytes(url: string): Uint8Array | null {
  const m = /^data:[^,]*?(;base64)?,(.*)$/s.exec(url);
  if (!m) return null;
  try {
    return m[1]
      ? Uint8Array.from(atob(m[2]!), (c) => c.charCodeAt(0))
      : new TextEncoder().encode(decodeURIComponent(m[2]!));
  } catch {
    return null;
  }
}

/**
 * Resolves each texture a material asked for, in this order: embedded content; the files
 * given with the model, by base name whatever the path in the file (`C:\Users\…\wood.PNG`
 * finds `textures/wood.png`); then relative URLs on the page's own origin (never another
 * origin, never file:). What is not found becomes a checker, and the report lists the paths tried.
 */
export async function resolveTextures(
  requests: TextureRequest[],
  r: TextureResolver,
  file: string,
  d: Diagnostics,
): Promise<TextureReport[]> {
  const cache = new Map<string, { source: TextureSource | null; report: TextureReport }>();
  const reports: TextureReport[] = [];
  for (const req of requests) {
    const colorSpace = LINEAR_SLOTS.has(req.slot) ? 'linear' : 'srgb';
    const key = `${req.url}|${colorSpace}|${req.wrapS}|${req.wrapT}`;
    let hit = cache.get(key);
    if (!hit) {
      hit = await resolveOne(req, r, file, d, colorSpace);
      cache.set(key, hit);
      reports.push(hit.report);
    }
    // A missing colour map shows as a checker; a missing data map (normal, bump, opacity,
    // specular) is left off, since a checker there would change the shape or cut holes.
    const colour = req.slot === 'diffuse' || req.slot === 'emissive';
    if (hit.source && (hit.report.status !== 'missing' || colour)) req.material.maps[req.slot] = hit.source;
  }
  return reports;
}

async function resolveOne(
  req: TextureRequest,
  r: TextureResolver,
  file: string,
  d: Diagnostics,
  colorSpace: 'srgb' | 'linear',
): Promise<{ source: TextureSource | null; report: TextureReport }> {
  const embeddedUrl = req.url.startsWith('blob:') || req.url.startsWith('data:');
  const name = embeddedUrl ? `${req.material.name} ${req.slot} map` : baseName(req.url);
  const tried: string[] = [];
  let bytes: Uint8Array | null = null;
  let status: TextureStatus = 'missing';
  let from: string | undefined;

  if (embeddedUrl) {
    tried.push('embedded');
    const blob = r.blobs.get(req.url);
    bytes = blob
      ? new Uint8Array(await blob.arrayBuffer())
      : req.url.startsWith('data:')
        ? dataUrlBytes(req.url)
        : null;
    if (bytes) status = 'embedded';
  } else {
    const base = baseName(req.url).toLowerCase();
    tried.push(`embedded:${base}`);
    bytes = r.embedded.get(base) ?? null;
    if (bytes) status = 'embedded';
    if (!bytes) {
      tried.push(`given files:${base}`);
      bytes = r.files.get(base) ?? null;
      if (bytes) {
        status = 'resolved';
        from = base;
      }
    }
    const relative = req.url.replace(/\\/g, '/');
    const absolute = /^([a-z]:|\/)/i.test(relative);
    const candidates = [...new Set([...(absolute ? [] : [relative]), baseName(relative)])];
    if (!bytes && r.resolveFile) {
      for (const c of candidates) {
        tried.push(`disk:${c}`);
        try {
          bytes = await r.resolveFile(c);
        } catch (e) {
          // A path the file rule refuses (src/node/files.ts): said once, with the rule; the search goes on by name.
          if (!hasCode(e, 'FBX_TEXTURE_REFUSED')) throw e;
          tried[tried.length - 1] = `disk:${c} (refused)`;
          d.warn('FBX_TEXTURE_REFUSED', file, e.message, name);
          continue;
        }
        if (bytes) {
          status = 'resolved';
          from = c;
          break;
        }
      }
    }
    if (!bytes && r.baseUrl) {
      for (const c of candidates) {
        const url = sameOriginUrl(c, r.baseUrl);
        if (!url) continue;
        tried.push(url);
        try {
          const res = await fetch(url);
          if (res.ok) {
            const body = new Uint8Array(await res.arrayBuffer());
            // A dev server or single-page host answers a missing file with its page: not an image.
            if (isWebPage(res.headers.get('content-type'), body)) {
              tried[tried.length - 1] = `${url} (the server answered with a web page)`;
              continue;
            }
            bytes = body;
            status = 'resolved';
            from = url;
            break;
          }
        } catch {
          /* not there; try the next */
        }
      }
    }
  }

  let image: ImageSource | null = null;
  if (bytes && r.decode) {
    const limits = r.limits ?? DEFAULT_LIMITS;
    try {
      // Held to the limits from its header, before a pixel is decoded: a small file can declare 20000×20000.
      const size = checkImageSize(bytes, name, limits);
      if (size) {
        r.decodedBytes = (r.decodedBytes ?? 0) + size.width * size.height * 4;
        within(limits, 'textureBytes', r.decodedBytes, 'the decoded bytes of its textures');
      }
      image = await (r.decoder ?? decodeImage)(bytes, name, limits);
    } catch (e) {
      if (hasCode(e, 'FBX_LIMIT')) d.warn('FBX_LIMIT', file, `${e.message} A checker is shown instead.`, name);
      else d.warn('FBX_TEXTURE_DECODE', file, `${(e as Error).message} A checker is shown instead.`, name);
      status = 'missing';
    }
  }
  if (status === 'missing') {
    if (!bytes)
      d.warn(
        'FBX_TEXTURE_MISSING',
        file,
        `texture not found; tried ${tried.join(', ')}. Drop the image files together with the model, or zip them together.`,
        name,
      );
    return {
      source: new TextureSource(missingTexture(), { name, colorSpace: 'srgb', wrapS: 'repeat', wrapT: 'repeat' }),
      report: { name, status, tried },
    };
  }
  d.info(
    status === 'embedded' ? 'FBX_TEXTURE_EMBEDDED' : 'FBX_TEXTURE_RESOLVED',
    file,
    status === 'embedded' ? 'embedded in the file.' : `found at ${from}.`,
    name,
  );
  // Without a decoder (Node), the map is known but carries a placeholder image.
  const source = new TextureSource(image ?? missingTexture(), { name, colorSpace, wrapS: req.wrapS, wrapT: req.wrapT });
  return { source, report: { name, status, ...(from ? { from } : {}), tried } };
}

/** An HTML answer where an image was asked for: by its type, or by its first bytes where the type is missing. */
export function isWebPage(contentType: string | null, body: Uint8Array): boolean {
  if (contentType && /^\s*(text\/html|application\/xhtml)/i.test(contentType)) return true;
  if (contentType && !/^\s*(text\/plain|application\/octet-stream)/i.test(contentType)) return false;
  const head = new TextDecoder('latin1').decode(body.subarray(0, 64)).trimStart().toLowerCase();
  return head.startsWith('<!doctype html') || head.startsWith('<html');
}

/** A relative path as a URL on `base`'s origin, or null if it would leave that origin or is not http(s). */
export function sameOriginUrl(path: string, base: string): string | null {
  try {
    const b = new URL(base);
    if (b.protocol !== 'http:' && b.protocol !== 'https:') return null;
    const u = new URL(path.split('/').map(encodeURIComponent).join('/'), b);
    return u.origin === b.origin ? u.href : null;
  } catch {
    return null;
  }
}
