// `npx tsx scripts/mixer-fidelity.ts [DIR]`: valo's poses against three.js's AnimationMixer.
// For every animated FBX below DIR (default ../shared/corpus) that both load, each clip is
// sampled at its start, middle and end. valo poses with quaternion rotation, as the mixer
// interpolates, and deforms on the CPU; three.js poses its SkinnedMesh, with morphs too, on
// the same bytes FBXLoader reads for valo. It prints their world bounds' agreement, in the
// file's own frame, relative to the pose's diagonal, and every clip where they differ.
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { AnimationMixer, Box3, LoopOnce } from 'three';
import { runFBXLoader } from '../src/fbx/fbxloader.ts';
import { loaderTree } from '../src/fbx/loader-tree.ts';
import { loadInProcess } from '../src/fbx/parse.ts';
import { preflight } from '../src/fbx/preflight.ts';
import { AnimationPlayer } from '../src/scene/animation-player.ts';

const dir = resolve(process.argv[2] ?? '../shared/corpus');
if (!existsSync(dir)) {
  console.log(`mixer-fidelity: ${dir} does not exist; nothing to run.`);
  process.exit(0);
}
const walk = (d: string): string[] =>
  readdirSync(d).flatMap((f) => {
    const p = join(d, f);
    return statSync(p).isDirectory() ? walk(p) : /\.fbx$/i.test(f) ? [p] : [];
  });

interface Row {
  file: string;
  clip: string;
  time: number;
  error: number;
  /** The same comparison in the pose the file stores, before either plays anything. */
  stored: number;
}

/** How far two boxes' corners are apart, relative to the first one's diagonal. */
function apart(a: { min: ArrayLike<number>; max: ArrayLike<number> }, b: Box3): number {
  const diag = Math.hypot(...[0, 1, 2].map((k) => a.max[k]! - a.min[k]!)) || 1;
  let error = 0;
  for (let k = 0; k < 3; k++)
    error = Math.max(error, Math.abs(a.min[k]! - b.min.getComponent(k)), Math.abs(a.max[k]! - b.max.getComponent(k)));
  return error / diag;
}
const rows: Row[] = [];
const skipped: string[] = [];
const TOLERANCE = 1e-3;
const quiet = console.warn;

for (const abs of walk(dir).sort()) {
  const file = relative(dir, abs);
  const bytes = new Uint8Array(readFileSync(abs));
  let pre;
  try {
    pre = preflight(bytes, file);
  } catch {
    continue;
  }
  if (!pre.info.clips.some((c) => c.channels > 0)) continue;
  try {
    const result = await loadInProcess([{ name: file, data: bytes }], { decodeImages: false, timeoutMs: 60_000 });
    const f = result.files[0]!;
    f.root.matrix = null; // the file's own frame, as three.js shows it
    console.warn = () => {};
    // The file whole, curves included, for FBXLoader's own clips.
    const run = runFBXLoader(pre.rewrite ? loaderTree(pre.tree.nodes, null) : pre.bytes);
    console.warn = quiet;
    const group = run.group;
    const mixer = new AnimationMixer(group);
    const player = new AnimationPlayer(f.root, f.clips, { deform: true, rotation: 'quaternion' });
    player.loop = 'once';
    // The stored pose of both, before anything plays.
    player.stop();
    group.updateMatrixWorld(true);
    const stored = apart(f.root.worldBounds(), new Box3().setFromObject(group, true));
    for (const clip of f.clips) {
      if (clip.channels === 0) continue;
      const theirs = group.animations.find((a) => a.name === clip.name);
      if (!theirs) {
        skipped.push(`${file} "${clip.name}": FBXLoader made no clip of that name`);
        continue;
      }
      for (const t of [0, clip.duration / 2, clip.duration]) {
        player.play(clip).pause();
        player.time = t;
        player.apply();
        const ours = f.root.worldBounds();
        mixer.stopAllAction();
        // Held at its end, as valo's 'once' loop is (a repeating action wraps to its start there).
        const action = mixer.clipAction(theirs).setLoop(LoopOnce, 1);
        action.clampWhenFinished = true;
        action.reset().play();
        // FBXLoader's tracks keep the file's own times.
        mixer.setTime(clip.start + t);
        group.updateMatrixWorld(true);
        const error = apart(ours, new Box3().setFromObject(group, true));
        rows.push({ file, clip: clip.name, time: +t.toFixed(4), error, stored });
      }
    }
    run.release();
  } catch (e) {
    console.warn = quiet;
    skipped.push(`${file}: ${(e as Error).message.split('\n')[0]}`);
  }
}

const differing = rows.filter((r) => !(r.error <= TOLERANCE));
/**
 * Why a pose differs: the stored pose already (transform and skin semantics, not animation),
 * or, by what the ufbx test file exercises, the part of the animation the two evaluate apart.
 */
const cause = (r: Row) =>
  !(r.stored <= TOLERANCE)
    ? 'stored pose differs too'
    : /layer/i.test(r.file)
      ? 'animation layers'
      : /pivot/i.test(r.file)
        ? 'animated nodes with pivots'
        : /tangent|clamp|interpolation|stepped|keyframe|spline|auto_bias/i.test(r.file)
          ? 'cubic keys and their tangents'
          : /inherit/i.test(r.file)
            ? 'scale inheritance'
            : 'other';
const clips = new Set(rows.map((r) => `${r.file} ${r.clip}`));
const bad = new Set(differing.map((r) => `${r.file} ${r.clip}`));
console.log(`# valo against three.js's AnimationMixer: ${dir}\n`);
console.log(
  `${rows.length} poses of ${clips.size} clips in ${new Set(rows.map((r) => r.file)).size} files; ${rows.length - differing.length} agree within ${TOLERANCE} of the pose's diagonal, ${bad.size} clips differ somewhere.\n`,
);
const causes = new Map<string, Set<string>>();
for (const r of differing)
  (causes.get(cause(r)) ?? causes.set(cause(r), new Set()).get(cause(r))!).add(`${r.file} ${r.clip}`);
console.log('| cause | clips |\n|---|---|');
for (const [c, set] of causes) console.log(`| ${c} | ${set.size} |`);
if (differing.length) {
  console.log(
    '\n| file | clip | time (s) | bounds error / diagonal | stored pose | cause |\n|---|---|---|---|---|---|',
  );
  for (const r of differing)
    console.log(
      `| ${r.file} | ${r.clip} | ${r.time} | ${r.error.toExponential(2)} | ${r.stored.toExponential(2)} | ${cause(r)} |`,
    );
}
if (skipped.length) console.log(`\nNot compared:\n${skipped.map((s) => `- ${s}`).join('\n')}`);
