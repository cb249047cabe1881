// Engines by name: `chromium` (the viewer page in headless Chromium) or `gl` (headless-gl in
// this process). The command line and createScreenshotter start theirs here.
import { GLSession } from './gl-session.js';
import { RenderSession, type RenderEngine, type SessionOptions } from './session.js';

/** Starts the engine the options name; Chromium without one. */
export async function startEngine(o: SessionOptions = {}): Promise<RenderEngine> {
  return o.engine === 'gl' ? GLSession.start(o) : RenderSession.start(o);
}
