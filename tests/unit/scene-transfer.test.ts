// A scene the worker loads reaches the page through packScene/unpackScene: it must pose as
// the scene in the worker does, rigs of nodes no clip moves included (an Rrs child of a
// scaled, animated parent is recomposed from its rig every frame).
import { expect, test } from 'vitest';
import { packScene, unpackScene } from '../../src/fbx/scene-transfer';
import { AnimationPlayer } from '../../src/scene/animation-player';
import type { Node } from '../../src/scene/node';
import { animatedScene } from '../fuzz/animated-scene';

const flatten = (root: Node) => {
  const out: Node[] = [];
  root.traverse((n) => void out.push(n));
  return out;
};

test('a scene packed for the page poses as the one packed, at every time', () => {
  const scene = animatedScene();
  const { packed } = packScene([scene], [scene.clips]);
  const { roots, clips } = unpackScene(structuredClone(packed));
  const back = roots[0]!;
  expect(flatten(back).map((n) => n.rig)).toEqual(flatten(scene).map((n) => n.rig));
  for (const time of [0, 0.4, 1.1, 1.9]) {
    for (const [root, list] of [
      [scene, scene.clips],
      [back, clips[0]!],
    ] as const) {
      const p = new AnimationPlayer(root, list, { deform: true });
      p.time = time;
      p.apply();
    }
    const [a, b] = [flatten(scene), flatten(back)];
    for (let i = 0; i < a.length; i++)
      expect(Array.from(b[i]!.worldMatrix), `${a[i]!.name} at ${time}`).toEqual(Array.from(a[i]!.worldMatrix));
    const [ma, mb] = [a.find((n) => n.mesh)!.mesh!, b.find((n) => n.mesh)!.mesh!];
    expect(Buffer.compare(Buffer.from(mb.geometry.vertices), Buffer.from(ma.geometry.vertices))).toBe(0);
  }
});
