// A small scene that uses every part of .valo version 2, built by valo's own code: a strip
// skinned to two bones, with a blend shape, under nodes with FBX rigs (pivots, pre-rotation,
// each inherit type), a point light and a camera, and one clip that moves all of them with
// constant, linear and cubic keys and every extrapolation. The readers' contract test and
// the fuzzers mutate it; the unit tests pose it through both readers.
import { mat4 } from 'gl-matrix';
import { Camera } from '../../src/scene/camera';
import { Clip } from '../../src/scene/clip';
import { AnimationCurve, INTERPOLATIONS, curveFromKeys, type Interpolation } from '../../src/scene/curve';
import { deformAll, makeDeformable, morphNormals } from '../../src/scene/deform';
import { Geometry } from '../../src/scene/geometry';
import { PointLight } from '../../src/scene/light';
import { Material } from '../../src/scene/material';
import { Mesh } from '../../src/scene/mesh';
import { Node } from '../../src/scene/node';
import { Scene } from '../../src/scene/scene';
import { composeRig, rootState, type TransformRig } from '../../src/scene/transform-rig';

const ROWS = 6;

/** Two columns of vertices up the strip, bound to bone 0 at the bottom and bone 1 at the top. */
function strip(): Geometry {
  const n = ROWS * 2;
  const stride = 48; // position, normal, 4 × ushort bone, 4 × float weight
  const bytes = new ArrayBuffer(n * stride);
  const f = new Float32Array(bytes);
  const u = new Uint16Array(bytes);
  for (let r = 0; r < ROWS; r++)
    for (let c = 0; c < 2; c++) {
      const v = r * 2 + c;
      f.set([c - 0.5, (r / (ROWS - 1)) * 2, 0, 0, 0, 1], (v * stride) / 4);
      const w = r / (ROWS - 1);
      u.set([0, 1, 0, 0], (v * stride + 24) / 2);
      f.set([1 - w, w, 0, 0], (v * stride + 32) / 4);
    }
  const indices: number[] = [];
  for (let r = 0; r + 1 < ROWS; r++) {
    const a = r * 2;
    indices.push(a, a + 1, a + 3, a, a + 3, a + 2);
  }
  return new Geometry({
    vertices: bytes,
    layout: {
      stride,
      attributes: [
        { name: 'aPosition', size: 3, type: 'float', offset: 0 },
        { name: 'aNormal', size: 3, type: 'float', offset: 12 },
        { name: 'aSkinIndex', size: 4, type: 'ushort', offset: 24, integer: true },
        { name: 'aSkinWeight', size: 4, type: 'float', offset: 32 },
      ],
    },
    indices: Uint16Array.from(indices),
  });
}

function curve(
  keys: [number, number][],
  interpolation: Interpolation,
  pre = 'constant',
  post = 'constant',
): AnimationCurve {
  const c = curveFromKeys(keys, interpolation);
  c.keys.interpolation.fill(INTERPOLATIONS.indexOf(interpolation));
  return new AnimationCurve(c.keys, {
    pre: { mode: pre as 'constant', repeat: -1 },
    post: { mode: post as 'constant', repeat: 2 },
    defaultValue: 0,
  });
}

export function animatedScene(): Scene {
  const scene = new Scene('animated.fbx');
  const rigged = (name: string, rig: TransformRig): Node => {
    const n = new Node({ name });
    n.rig = rig;
    return n;
  };
  const hips = rigged('hips', { translation: [0, 0.1, 0], preRotation: [0, 0, 5], scale: [1, 1.5, 1], inheritType: 1 });
  const spine = rigged('spine', {
    translation: [0, 1, 0],
    rotation: [0, 0, 10],
    rotationPivot: [0.1, 0, 0],
    scalingPivot: [0, 0.2, 0],
    postRotation: [3, 0, 0],
    eulerOrder: 'YXZ',
    inheritType: 0,
  });
  const tip = rigged('tip', { translation: [0, 0.5, 0], scale: [0.5, 0.5, 0.5], inheritType: 2 });
  scene.add(hips);
  hips.add(spine);
  spine.add(tip);
  const body = new Node({ name: 'body' });
  scene.add(body);
  const lamp = new Node({ name: 'lamp', position: [2, 3, 2] });
  lamp.light = new PointLight({ color: [1, 0.9, 0.8], intensity: 0.8 });
  scene.add(lamp);
  const eye = new Node({ name: 'eye', position: [0, 1, 5] });
  eye.camera = new Camera({ fov: 40 });
  scene.add(eye);
  // Each rig composes to its local matrix, as the bridge sets them.
  const compose = (n: Node, parent = rootState()) => {
    const r = n.rig ? composeRig(n.rig, parent) : null;
    if (r) n.matrix = r.local;
    for (const c of n.children) compose(c, r?.state ?? parent);
  };
  compose(hips);
  scene.updateWorldMatrix();

  const geometry = strip();
  const mesh = makeDeformable(
    new Mesh(geometry, [new Material({ name: 'skin', diffuse: [0.8, 0.3, 0.2] })], undefined, 'strip'),
  );
  const bind = new Float32Array(32);
  bind.set(mat4.invert(mat4.create(), hips.worldMatrix) as Float32Array, 0);
  bind.set(mat4.invert(mat4.create(), spine.worldMatrix) as Float32Array, 16);
  mesh.skin = { bones: [hips, spine], bindTransforms: bind, method: 'linear' };
  // A bulge out of the strip's plane, so that it turns the normals too.
  const bulge = new Float32Array(ROWS * 2 * 3);
  for (let v = 0; v < ROWS * 2; v++) {
    bulge[v * 3] = v % 2 ? 0.1 : -0.1;
    bulge[v * 3 + 2] = 0.4 * Math.sin(Math.floor(v / 2) * 1.3) * (v % 2 ? 1 : 0.5);
  }
  mesh.morphTargets = [
    { name: 'bulge', position: bulge, relative: true, weight: 0 },
    { name: 'flat', position: new Float32Array(ROWS * 2 * 3), relative: true, weight: 0.25 },
  ];
  for (const t of mesh.morphTargets) t.normal = morphNormals(geometry, t);
  body.mesh = mesh;
  deformAll(scene);

  scene.clips = [
    new Clip({
      name: 'wave',
      start: 0.5,
      duration: 2,
      frameRate: 24,
      transforms: [
        {
          node: hips,
          rig: hips.rig!,
          translation: [
            curve(
              [
                [0.5, 0],
                [2.5, 0.5],
              ],
              'linear',
              'constant',
              'slope',
            ),
            null,
            null,
          ],
          rotation: null,
          scale: null,
        },
        {
          node: spine,
          rig: spine.rig!,
          translation: null,
          rotation: [
            null,
            curve(
              [
                [0.5, 0],
                [1.5, 30],
              ],
              'constant',
              'repeat',
            ),
            curve(
              [
                [0.5, -20],
                [1.5, 40],
                [2.5, -20],
              ],
              'cubic',
              'mirror',
              'repeat-relative',
            ),
          ],
          scale: [
            curve(
              [
                [0.5, 1],
                [2.5, 1.3],
              ],
              'constant-next',
            ),
            null,
            null,
          ],
        },
      ],
      weights: [
        {
          mesh,
          target: 0,
          curve: curve(
            [
              [0.5, 0],
              [1.5, 100],
              [2.5, 0],
            ],
            'cubic',
          ),
        },
      ],
      lights: [
        {
          light: lamp.light,
          intensity: curve(
            [
              [0.5, 50],
              [2.5, 150],
            ],
            'linear',
          ),
          color: [
            curve(
              [
                [0.5, 1],
                [2.5, 0.2],
              ],
              'linear',
            ),
            null,
            null,
          ],
        },
      ],
      cameras: [
        {
          camera: eye.camera,
          fov: curve(
            [
              [0.5, 40],
              [2.5, 60],
            ],
            'linear',
            'mirror',
            'mirror',
          ),
        },
      ],
    }),
    new Clip({ name: 'still', start: 0, duration: 0, frameRate: 30 }),
  ];
  return scene;
}
