// The tests launch Chromium exactly as `valo render` does.
export { CHROMIUM_ARGS, CHROMIUM_PATH } from '../src/cli/chromium.ts';
