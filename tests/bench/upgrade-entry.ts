// What tests/bench/upgrade.ts times, built as the package is (no test runner's transforms).
export { readFBXTree } from '../../src/fbx/fbx-tree.ts';
export { upgradeTree } from '../../src/fbx/upgrade.ts';
export { writeFBXBinary } from '../../src/fbx/fbx-writer.ts';
