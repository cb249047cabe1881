// The Chromium this repository's tests use: Debian's, on SwiftShader, for deterministic frames.
import { chromiumArgs } from '../src/testing/chromium.ts';

export const CHROMIUM_PATH = process.env.VALO_CHROMIUM ?? '/usr/bin/chromium';
// Sandboxed, as the product runs it, unless this is root (Chromium refuses its sandbox to root).
export const CHROMIUM_ARGS = chromiumArgs();
