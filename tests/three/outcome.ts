// What the comparison page is asked (tests/three/page.ts) and what it answers, shared with
// the runner in Node (tests/three/compare.ts), which must not load the page's modules.

export interface CompareJob {
  /** The file's URL on this server, and its folder's (textures are fetched from there). */
  url: string;
  width: number;
  height: number;
  /** Per-channel tolerance, out of 255. */
  tolerance: number;
  /** Hand both frames back, for a look at a file that differs. */
  images?: boolean;
}

export interface CompareOutcome {
  /** Why the file was not compared (no triangles, animated, a load error), or null. */
  skipped: string | null;
  /** Pixels either renderer covered. */
  foreground: number;
  /** Of those, within the tolerance in every channel. */
  within: number;
  /** Foreground pixels only one of the two covered. */
  coverageOnly: number;
  /** The mean absolute difference over the foreground, per channel, 0–255. */
  meanDiff: number;
  /** Textures valo could not find (both then draw its checker). */
  missingTextures: number;
  triangles: number;
  /** valo's diagnostics for the file: where it departs from FBXLoader on purpose, it says so. */
  diagnostics: { code: string; message: string }[];
  /** The two frames, RGBA bottom row first, when asked for (base64). */
  images?: { three: string; valo: string };
}

/** The figures of a file that was not compared. */
export function noOutcome(): Omit<CompareOutcome, 'skipped'> {
  return { foreground: 0, within: 0, coverageOnly: 0, meanDiff: 0, missingTextures: 0, triangles: 0, diagnostics: [] };
}
