// Playback of a scene's clips. The caller calls update(dt) once a frame; the pose is a pure
// function of the clip and its time (and, during a cross-fade, of the other clip and the
// fade's progress), so a clip at time t gives the same frame whatever path led there.
// Seeking, scrubbing and a render at a fixed time all go through apply().
import { mat4, quat, vec3 } from 'gl-matrix';
import type { Clip, ClipPose, RotationInterpolation } from './clip.js';
import { applyPoseValues, decompose, poseScene, sampleClip } from './clip.js';
import { deformAll } from './deform.js';
import type { Mesh } from './mesh.js';
import type { Node } from './node.js';

/** What happens at a clip's end: start again, stop there, or run back. */
export type LoopMode = 'repeat' | 'once' | 'pingpong';

export interface AnimationPlayerOptions {
  /**
   * Rotation between keys: 'euler' evaluates each angle's curve, as the FBX SDK, Maya and
   * ufbx do (the default, and what the files' own frames show); 'quaternion' turns the keys
   * to quaternions and slerps between them, as three.js's AnimationMixer does.
   */
  rotation?: RotationInterpolation;
  /**
   * Deform skinned and blend-shaped meshes on the CPU after each pose (scene/deform.ts), for
   * their vertex positions and exact bounds without a renderer. Default false: a Renderer
   * deforms what it draws, on the GPU where it can.
   */
  deform?: boolean;
}

interface Fade {
  from: Clip;
  /** The clip faded from keeps running on its own time line. */
  cursor: number;
  elapsed: number;
  duration: number;
}

export class AnimationPlayer {
  readonly root: Node;
  readonly clips: readonly Clip[];
  clip: Clip | null;
  playing = false;
  /** Clip seconds per second of update(dt); negative plays backwards. */
  speed = 1;
  loop: LoopMode = 'repeat';
  rotation: RotationInterpolation;
  /** Whether apply() deforms the meshes on the CPU too (see AnimationPlayerOptions.deform). */
  deform: boolean;
  /** Unbounded play position; `time` is it folded into the clip by the loop mode. */
  private cursor = 0;
  private fade: Fade | null = null;
  private shown = false;
  /** Each animated mesh's stored weights (node transforms come back from their rigs). */
  private readonly restWeights = new Map<Mesh, Float32Array | undefined>();

  constructor(root: Node, clips: readonly Clip[], o: AnimationPlayerOptions = {}) {
    this.root = root;
    this.clips = clips;
    this.rotation = o.rotation ?? 'euler';
    this.deform = o.deform ?? false;
    // The first clip that moves anything (Mixamo files lead with an empty "Take 001").
    this.clip = clips.find((c) => c.channels > 0) ?? clips[0] ?? null;
    for (const c of clips)
      for (const w of c.weights)
        if (!this.restWeights.has(w.mesh)) this.restWeights.set(w.mesh, w.mesh.morphWeights?.slice());
  }

  /** Seconds from the clip's start, folded into [0, duration] by the loop mode. */
  get time(): number {
    return this.fold(this.cursor, this.clip);
  }

  set time(t: number) {
    this.cursor = Number.isFinite(t) ? t : 0;
  }

  /** The frame at the clip's frame rate. */
  get frame(): number {
    return this.clip ? Math.round(this.time * this.clip.frameRate + 1e-9) : 0;
  }

  /** A clip by itself, its name or its index; undefined where there is none. */
  find(clip: Clip | string | number): Clip | undefined {
    if (typeof clip === 'number') return this.clips[clip];
    if (typeof clip === 'string')
      return this.clips.find((c) => c.name === clip) ?? this.clips.find((c) => c.name.includes(clip));
    return this.clips.includes(clip) ? clip : undefined;
  }

  /** Plays `clip` from its start, or, with no argument, the current clip from where it is. */
  play(clip?: Clip | string | number): this {
    if (clip !== undefined) {
      const c = this.find(clip);
      if (!c)
        throw new RangeError(
          `no clip ${JSON.stringify(typeof clip === 'object' ? clip.name : clip)} among ${this.clips.length}`,
        );
      if (c !== this.clip) {
        this.clip = c;
        this.cursor = 0;
      }
      this.fade = null;
    }
    if (this.loop === 'once' && this.clip && this.cursor >= this.clip.duration) this.cursor = 0;
    this.playing = !!this.clip;
    return this;
  }

  pause(): this {
    this.playing = false;
    return this;
  }

  /** Whether the scene shows a pose of the clip: apply() or update() ran since the last stop(). */
  get posed(): boolean {
    return this.shown;
  }

  /** Stops and puts the scene back in the pose the file stores. */
  stop(): this {
    this.shown = false;
    this.playing = false;
    this.cursor = 0;
    this.fade = null;
    this.restore();
    poseScene(this.root, null);
    this.root.updateWorldMatrix();
    if (this.deform) deformAll(this.root);
    return this;
  }

  /** Blends from the current clip, which keeps running, to `to` from its start over `seconds`. */
  crossFade(to: Clip | string | number, seconds: number): this {
    const c = this.find(to);
    if (!c) throw new RangeError(`no clip ${JSON.stringify(typeof to === 'object' ? to.name : to)}`);
    if (this.clip && this.clip !== c && seconds > 0)
      this.fade = { from: this.clip, cursor: this.cursor, elapsed: 0, duration: seconds };
    else this.fade = null;
    this.clip = c;
    this.cursor = 0;
    this.playing = true;
    return this;
  }

  /** Advances by `dt` seconds (when playing) and poses the scene. */
  update(dt: number): void {
    if (this.playing && this.clip && Number.isFinite(dt)) {
      const step = dt * this.speed;
      this.cursor += step;
      if (this.loop === 'once' && (this.cursor >= this.clip.duration || this.cursor <= 0)) {
        this.cursor = Math.min(Math.max(this.cursor, 0), this.clip.duration);
        this.playing = false;
      }
      if (this.fade) {
        this.fade.cursor += step;
        this.fade.elapsed += Math.abs(dt);
        if (this.fade.elapsed >= this.fade.duration) this.fade = null;
      }
    }
    this.apply();
  }

  /** Poses the scene for the current clip and time: node matrices, weights, lights, then the deformed meshes. */
  apply(): void {
    this.restore();
    const clip = this.clip;
    this.shown = !!clip;
    if (clip) {
      const to = sampleClip(clip, this.time, this.rotation);
      if (this.fade) {
        const from = sampleClip(this.fade.from, this.fold(this.fade.cursor, this.fade.from), this.rotation);
        this.blend(from, to, this.fade.elapsed / this.fade.duration);
      } else {
        poseScene(this.root, to);
        applyPoseValues(to);
      }
    } else poseScene(this.root, null);
    this.root.updateWorldMatrix();
    if (this.deform) deformAll(this.root);
  }

  private fold(cursor: number, clip: Clip | null): number {
    const d = clip?.duration ?? 0;
    if (!(d > 0)) return 0;
    if (this.loop === 'once') return Math.min(Math.max(cursor, 0), d);
    if (this.loop === 'pingpong') {
      const p = ((cursor % (2 * d)) + 2 * d) % (2 * d);
      return p <= d ? p : 2 * d - p;
    }
    const r = ((cursor % d) + d) % d;
    // The end of a repeating clip is its start, except exactly at the end of a first run.
    return r === 0 && cursor > 0 ? (cursor === d ? d : 0) : r;
  }

  private restore(): void {
    for (const [mesh, w] of this.restWeights) {
      if (w) mesh.morphWeights = w.slice();
      else delete mesh.morphWeights;
    }
  }

  /** Each node's local matrix between the two poses (translation and scale lerped, rotation slerped), weight w of `to`. */
  private blend(from: ClipPose, to: ClipPose, w: number): void {
    const a = poseScene(this.root, from);
    const b = poseScene(this.root, to);
    for (const [node, m] of b) {
      const p = decompose(a.get(node) ?? m);
      const q = decompose(m);
      node.matrix = mat4.fromRotationTranslationScale(
        mat4.create(),
        quat.slerp(quat.create(), p.r, q.r, w),
        vec3.lerp(vec3.create(), p.t, q.t, w),
        vec3.lerp(vec3.create(), p.s, q.s, w),
      );
    }
    applyPoseValues(from);
    const fromWeights = new Map([...this.restWeights.keys()].map((m) => [m, m.morphWeights?.slice()]));
    this.restore();
    applyPoseValues(to);
    for (const [mesh, fw] of fromWeights) {
      const tw = mesh.morphWeights;
      if (fw && tw) for (let i = 0; i < tw.length; i++) tw[i] = fw[i]! + (tw[i]! - fw[i]!) * w;
    }
  }
}
