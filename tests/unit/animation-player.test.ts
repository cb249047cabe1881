import { describe, expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { AnimationPlayer } from '../../src/scene/animation-player';
import { Clip, sampleClip } from '../../src/scene/clip';
import { curveFromKeys } from '../../src/scene/curve';
import { Node } from '../../src/scene/node';
import { composeRig, rootState } from '../../src/scene/transform-rig';

/** A root with one rigged child that two clips move: `slide` along X (0 → 10 over 2 s), `spin` about Z (0 → 90° over 1 s). */
function scene() {
  const root = new Node({ name: 'root' });
  const child = new Node({ name: 'child' });
  child.rig = { translation: [0, 5, 0] };
  child.matrix = composeRig(child.rig, rootState()).local;
  root.add(child);
  const slide = new Clip({
    name: 'slide',
    start: 0,
    duration: 2,
    frameRate: 24,
    transforms: [
      {
        node: child,
        rig: child.rig,
        translation: [
          curveFromKeys([
            [0, 0],
            [2, 10],
          ]),
          null,
          null,
        ],
        rotation: null,
        scale: null,
      },
    ],
  });
  const spin = new Clip({
    name: 'Armature|spin',
    start: 1,
    duration: 1,
    frameRate: 30,
    transforms: [
      {
        node: child,
        rig: child.rig,
        translation: null,
        rotation: [
          null,
          null,
          curveFromKeys([
            [1, 0],
            [2, 90],
          ]),
        ],
        scale: null,
      },
    ],
  });
  return { root, child, slide, spin };
}
const x = (n: Node) => +n.worldMatrix[12]!.toFixed(6);
const y = (n: Node) => +n.worldMatrix[13]!.toFixed(6);

describe('AnimationPlayer', () => {
  test('plays a clip by name, part of a name or index; the pose is the clip at the time, stored channels kept', () => {
    const { root, child, slide, spin } = scene();
    const p = new AnimationPlayer(root, [slide, spin]);
    p.play('slide');
    p.update(0.5);
    expect([p.time, x(child), y(child)]).toEqual([0.5, 2.5, 5]);
    expect(p.frame).toBe(12);
    expect(p.find('spin')).toBe(spin);
    expect(p.find(1)).toBe(spin);
    expect(() => p.play('run')).toThrow(RangeError);
  });

  test('a time gives the same frame whatever path led there', () => {
    const { root, child, slide } = scene();
    const a = new AnimationPlayer(root, [slide]).play();
    for (let i = 0; i < 37; i++) a.update(1 / 60);
    const stepped = Array.from(child.worldMatrix);
    const b = new AnimationPlayer(root, [slide]);
    b.time = 37 / 60;
    b.apply();
    expect(Array.from(child.worldMatrix).map((v, i) => Math.abs(v - stepped[i]!) < 1e-9)).not.toContain(false);
  });

  test('loop modes: repeat wraps, once stops at the end, pingpong runs back', () => {
    const { root, child, slide } = scene();
    const p = new AnimationPlayer(root, [slide]).play();
    p.update(2.5);
    expect([p.time, x(child)]).toEqual([0.5, 2.5]);
    p.loop = 'pingpong';
    p.time = 2.5;
    p.apply();
    expect([p.time, x(child)]).toEqual([1.5, 7.5]);
    p.loop = 'once';
    p.time = 0;
    p.play().update(3);
    expect([p.time, p.playing, x(child)]).toEqual([2, false, 10]);
    // Played again from its end, a clip that ran once starts over.
    p.play();
    expect(p.time).toBe(0);
  });

  test('speed scales time, negative plays backwards; pause holds the pose', () => {
    const { root, child, slide } = scene();
    const p = new AnimationPlayer(root, [slide]).play();
    p.speed = 2;
    p.update(0.25);
    expect(x(child)).toBe(2.5);
    p.speed = -1;
    p.update(0.25);
    expect(x(child)).toBe(1.25);
    p.pause().update(1);
    expect(x(child)).toBe(1.25);
  });

  test('a clip that starts later on the file time line plays from its own start', () => {
    const { root, child, spin } = scene();
    const p = new AnimationPlayer(root, [spin]).play();
    p.update(0.5);
    // 45° about Z of the child at (0, 5, 0): its X axis turns halfway to Y.
    expect(+child.worldMatrix[1]!.toFixed(6)).toBeCloseTo(Math.SQRT1_2, 6);
    expect(sampleClip(spin, 0.5).trs[5]).toBeCloseTo(45, 9);
  });

  test('crossFade blends from the running clip to the next, then plays it alone; stop() puts back the stored pose', () => {
    const { root, child, slide, spin } = scene();
    const p = new AnimationPlayer(root, [slide, spin]).play('slide');
    p.update(1);
    p.crossFade('spin', 1);
    p.update(0.5);
    // Halfway: slide at 1.5 s (x 7.5) and spin at 0.5 s (x 0, turned 45°), blended evenly.
    expect(x(child)).toBeCloseTo(3.75, 6);
    p.update(0.6);
    expect(p.clip).toBe(spin);
    expect(x(child)).toBe(0);
    p.stop();
    expect(mat4.equals(child.matrix!, composeRig(child.rig!, rootState()).local)).toBe(true);
    expect([x(child), y(child)]).toEqual([0, 5]);
  });

  test("quaternion rotation, as three.js's mixer does, differs from Euler curves only between keys", () => {
    const { root, child } = scene();
    const turn = new Clip({
      name: 'turn',
      start: 0,
      duration: 1,
      frameRate: 30,
      transforms: [
        {
          node: child,
          rig: child.rig!,
          translation: null,
          rotation: [
            curveFromKeys([
              [0, 0],
              [1, 90],
            ]),
            curveFromKeys([
              [0, 0],
              [1, 90],
            ]),
            null,
          ],
          scale: null,
        },
      ],
    });
    const euler = new AnimationPlayer(root, [turn]);
    const slerp = new AnimationPlayer(root, [turn], { rotation: 'quaternion' });
    const at = (p: AnimationPlayer, t: number) => {
      p.time = t;
      p.apply();
      return Array.from(child.worldMatrix);
    };
    const same = (a: number[], b: number[]) => a.every((v, i) => Math.abs(v - b[i]!) < 1e-6);
    expect(same(at(euler, 1), at(slerp, 1))).toBe(true);
    expect(same(at(euler, 0.5), at(slerp, 0.5))).toBe(false);
  });
});
