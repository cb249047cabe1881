/**
 * valo/testing (Node only): screenshots of FBX, .valo and built scenes in headless Chromium, and PNG goldens for vitest or jest.
 *
 * @module valo/testing
 */
export {
  createScreenshotter,
  type Screenshotter,
  type ScreenshotterOptions,
  type ShotOptions,
  type ShotInput,
} from './screenshotter.js';
export {
  expectToMatchGolden,
  toMatchGolden,
  GoldenMismatchError,
  type GoldenOptions,
  type GoldenComparison,
  type GoldenMatchers,
} from './golden.js';
export {
  RenderSession,
  RenderError,
  type SessionOptions,
  type SessionJob,
  type EngineName,
  type RenderEngine,
} from './session.js';
export { GLSession } from './gl-session.js';
export { startEngine } from './engines.js';
export { findChromium, chromiumArgs, DETERMINISTIC_ARGS, NO_BROWSER_HINT } from './chromium.js';
export { PageServer, viewerRoot } from './page-server.js';
export type { RenderJob, RenderOutcome } from './protocol.js';
