import { describe, expect, test } from 'vitest';
import { frameRate, listClips, readCurve } from '../../src/fbx/animation';
import { activeStack, buildClips, findClip } from '../../src/fbx/clips';
import { sampleClip } from '../../src/scene/clip';
import { Node } from '../../src/scene/node';
import type { FBXDocument, FBXNode } from '../../src/fbx/fbx-tree';

const TICKS = 46186158000;
/** The curve's value at `ticks` (FBX time), as valo decodes and evaluates it. */
const evaluateCurve = (c: FBXNode, ticks: number) => readCurve(c)!.evaluate(ticks / TICKS);
const n = (name: string, props: FBXNode['props'] = [], children: FBXNode[] = []): FBXNode => ({
  name,
  props,
  children,
});
const prop = (name: string, ...values: (number | string)[]) => n('P', [name, 'Number', '', 'A', ...values]);

/** Keys at the given seconds; flags 4 is linear, 2 constant. */
function curve(id: number, keys: [number, number][], flags = 4): FBXNode {
  return n(
    'AnimationCurve',
    [id, 'AnimCurve::', ''],
    [
      n('KeyTime', [BigInt64Array.from(keys.map(([t]) => BigInt(Math.round(t * TICKS))))]),
      n('KeyValueFloat', [Float32Array.from(keys.map(([, v]) => v))]),
      n('KeyAttrFlags', [Int32Array.from([flags])]),
      n('KeyAttrRefCount', [Int32Array.from([keys.length])]),
    ],
  );
}

describe('animation poses', () => {
  test('a curve holds its ends, steps or interpolates between keys, and is exact at each key', () => {
    const linear = curve(1, [
      [0, 2],
      [1, 4],
    ]);
    expect(evaluateCurve(linear, -TICKS)).toBe(2);
    expect(evaluateCurve(linear, TICKS / 4)).toBeCloseTo(2.5, 6);
    expect(evaluateCurve(linear, TICKS)).toBe(4);
    expect(evaluateCurve(linear, 5 * TICKS)).toBe(4);
    expect(
      evaluateCurve(
        curve(
          2,
          [
            [0, 2],
            [1, 4],
          ],
          2,
        ),
        TICKS / 2,
      ),
    ).toBe(2);
  });

  test('the named stack (or one whose name contains it, as Blender writes Armature|Action) poses its models', () => {
    const model = 100;
    const doc = {
      format: 'binary',
      version: 7400,
      nodes: [
        n(
          'Objects',
          [],
          [
            n(
              'AnimationStack',
              [10, 'Armature|Idle\u0000\u0001AnimStack', ''],
              [n('Properties70', [], [prop('LocalStart', 0)])],
            ),
            n(
              'AnimationStack',
              [20, 'Armature|Walk\u0000\u0001AnimStack', ''],
              [n('Properties70', [], [prop('LocalStart', 0)])],
            ),
            n('AnimationLayer', [11, 'Layer', '']),
            n('AnimationLayer', [21, 'Layer', '']),
            n(
              'AnimationCurveNode',
              [12, 'T', ''],
              [n('Properties70', [], [prop('d|X', 0), prop('d|Y', 7), prop('d|Z', 0)])],
            ),
            n(
              'AnimationCurveNode',
              [22, 'T', ''],
              [n('Properties70', [], [prop('d|X', 0), prop('d|Y', 0), prop('d|Z', 0)])],
            ),
            curve(13, [
              [0, 1],
              [2, 3],
            ]),
            curve(23, [
              [0, -5],
              [2, -5],
            ]),
          ],
        ),
        n(
          'Connections',
          [],
          [
            n('C', ['OO', 11, 10]),
            n('C', ['OO', 21, 20]),
            n('C', ['OO', 12, 11]),
            n('C', ['OO', 22, 21]),
            n('C', ['OP', 12, model, 'Lcl Translation']),
            n('C', ['OP', 22, model, 'Lcl Translation']),
            n('C', ['OP', 13, 12, 'd|X']),
            n('C', ['OP', 23, 22, 'd|X']),
          ],
        ),
      ],
    } as unknown as FBXDocument;
    const node = new Node({ name: 'model' });
    const clips = buildClips(doc, {
      rigs: new Map([['100', { node, rig: { translation: [9, 9, 9] }, parentScale: [1, 1, 1] }]]),
      meshes: new Map(),
      lights: new Map(),
      cameras: new Map(),
    });
    const idle = findClip(clips, undefined, activeStack(doc))!;
    expect(idle.name).toBe('Armature|Idle');
    expect(idle.animates(node)).toBe(true);
    // d|X from its curve at 1 s; d|Y and d|Z from the curve node's own values.
    expect(Array.from(sampleClip(idle, 1).trs.subarray(0, 3))).toEqual([2, 7, 0]);
    const walk = findClip(clips, 'Walk')!;
    expect([walk.name, sampleClip(walk, 0).trs[0]]).toEqual(['Armature|Walk', -5]);
    expect(findClip(clips, 'Run')).toBeUndefined();
  });

  test('each stack is a clip: its time span, else its keys; the file frame rate; its bound curve nodes', () => {
    const doc = {
      format: 'binary',
      version: 7400,
      nodes: [
        n('GlobalSettings', [], [n('Properties70', [], [prop('TimeMode', 11)])]),
        n(
          'Objects',
          [],
          [
            n(
              'AnimationStack',
              [10, 'Idle\u0000\u0001AnimStack', ''],
              [n('Properties70', [], [prop('LocalStart', TICKS / 2), prop('LocalStop', 3 * TICKS)])],
            ),
            n('AnimationStack', [20, 'AnimStack::Walk', ''], [n('Properties70', [], [])]),
            n('AnimationStack', [30, 'Empty\u0000\u0001AnimStack', '']),
            n('AnimationLayer', [11, 'Layer', '']),
            n('AnimationLayer', [21, 'Layer', '']),
            n('AnimationCurveNode', [12, 'T', '']),
            n('AnimationCurveNode', [13, 'R', '']),
            n('AnimationCurveNode', [22, 'T', '']),
            curve(23, [
              [0.25, 1],
              [1.75, 3],
            ]),
          ],
        ),
        n(
          'Connections',
          [],
          [
            n('C', ['OO', 11, 10]),
            n('C', ['OO', 21, 20]),
            n('C', ['OO', 12, 11]),
            n('C', ['OO', 13, 11]),
            n('C', ['OO', 22, 21]),
            n('C', ['OP', 12, 100, 'Lcl Translation']),
            n('C', ['OP', 13, 100, 'Lcl Rotation']),
            n('C', ['OP', 22, 100, 'Lcl Translation']),
            n('C', ['OP', 23, 22, 'd|X']),
          ],
        ),
      ],
    } as unknown as FBXDocument;
    expect(frameRate(doc)).toBe(24);
    expect(listClips(doc)).toEqual([
      { name: 'Idle', start: 0.5, duration: 2.5, frameRate: 24, channels: 2 },
      { name: 'Walk', start: 0.25, duration: 1.5, frameRate: 24, channels: 1 },
      { name: 'Empty', start: 0, duration: 0, frameRate: 24, channels: 0 },
    ]);
    const custom = {
      ...doc,
      nodes: [n('GlobalSettings', [], [n('Properties70', [], [prop('TimeMode', 14), prop('CustomFrameRate', 12.5)])])],
    };
    expect(frameRate(custom as FBXDocument)).toBe(12.5);
    expect(frameRate({ ...doc, nodes: [] } as FBXDocument)).toBe(30);
  });
});
