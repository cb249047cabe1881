// The Chromium this repository's tests use: Debian's, on SwiftShader, for deterministic frames.
import { DETERMINISTIC_ARGS } from '../src/testing/chromium.ts';

export const CHROMIUM_PATH = process.env.VALO_CHROMIUM ?? '/usr/bin/chromium';
export const CHROMIUM_ARGS = ['--no-sandbox', ...DETERMINISTIC_ARGS];
