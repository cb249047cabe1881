import type { Limits } from '../limits.js';
// What crosses between Node and the viewer page (web/main.ts, window.valo.render): one render
// at a time, as plain data.

/** One render in the page. */
export interface RenderJob {
  /** Model URLs on the page's own origin; or `files`, the bytes themselves. */
  models?: string[];
  files?: { name: string; base64: string }[];
  width: number;
  height: number;
  mode?: string;
  /** `px,py,pz,tx,ty,tz,fov`; without it the scene is framed as the viewer frames it. */
  camera?: string;
  /** `#rrggbb`; the viewer's own background without it. */
  background?: string;
  grid?: boolean;
  /** The animation clip to pose (its name, or a part of it); the file's active clip where only `time` is given. */
  clip?: string;
  /** Seconds from the clip's start: the scene posed by the player at that time. Without `clip` and `time`, the pose the file stores. */
  time?: number;
  /** Where skinned meshes deform: the vertex shader, or valo's CPU reference path; the renderer's choice for the device without it. */
  skinning?: 'gpu' | 'cpu';
  /** Stage-file URLs linked in place of the mode's shaders. */
  shaders?: string[];
  /** Multisample antialiasing (MSAA_SAMPLES a pixel); default true. */
  antialias?: boolean;
  /** The key light's shadows, on the model and the ground under it; default false. */
  shadows?: boolean;
  /** Budgets for the load (src/limits.ts), over the defaults. */
  limits?: Partial<Limits>;
}

/** The frame as a PNG data URL, or why the model could not be shown. */
export type RenderOutcome =
  { png: string } | { error: string; diagnostics: { level: string; code: string; file?: string; message: string }[] };
