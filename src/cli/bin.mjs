#!/usr/bin/env node
// Entry point for `npx valo`: registers tsx for the TypeScript sources, then runs the CLI.
import { register } from 'tsx/esm/api';

register();
await import('./valo.ts');
