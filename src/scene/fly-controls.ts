import { vec3 } from 'gl-matrix';
import { capture } from './pointer-capture.js';
import type { Camera } from './camera.js';

export interface FlyOptions {
  /** World units per second. */
  speed?: number;
  /** Radians per CSS pixel of drag. */
  lookSpeed?: number;
  keyTarget?: EventTarget;
}

const MOVES: Record<string, [forward: number, right: number, up: number]> = {
  KeyW: [1, 0, 0],
  ArrowUp: [1, 0, 0],
  KeyS: [-1, 0, 0],
  ArrowDown: [-1, 0, 0],
  KeyA: [0, -1, 0],
  ArrowLeft: [0, -1, 0],
  KeyD: [0, 1, 0],
  ArrowRight: [0, 1, 0],
  KeyE: [0, 0, 1],
  PageUp: [0, 0, 1],
  KeyQ: [0, 0, -1],
  PageDown: [0, 0, -1],
};

/**
 * First-person flight: WASD or arrows move, Q/E go down and up, Shift is faster; drag
 * (mouse or touch) looks around, the wheel changes speed. The target stays in front of
 * the camera at the same distance, so orbit controls can take over again.
 */
export class FlyControls {
  speed: number;
  lookSpeed: number;
  enabled = true;
  private held = new Set<string>();
  private boost = false;
  private look: { id: number; x: number; y: number } | null = null;
  private pendingYaw = 0;
  private pendingPitch = 0;
  private readonly keyTarget: EventTarget;

  constructor(
    readonly camera: Camera,
    readonly element: HTMLElement,
    o: FlyOptions = {},
  ) {
    this.speed = o.speed ?? Math.max(camera.distance(), 1);
    this.lookSpeed = o.lookSpeed ?? 0.004;
    this.keyTarget = o.keyTarget ?? element;
    this.keyTarget.addEventListener('keydown', this.onKeyDown as EventListener);
    this.keyTarget.addEventListener('keyup', this.onKeyUp as EventListener);
    window.addEventListener('blur', this.onBlur);
    element.addEventListener('pointerdown', this.onPointerDown);
    element.addEventListener('pointermove', this.onPointerMove);
    element.addEventListener('pointerup', this.onPointerUp);
    element.addEventListener('pointercancel', this.onPointerUp);
    element.addEventListener('wheel', this.onWheel, { passive: false });
  }

  dispose(): void {
    this.keyTarget.removeEventListener('keydown', this.onKeyDown as EventListener);
    this.keyTarget.removeEventListener('keyup', this.onKeyUp as EventListener);
    window.removeEventListener('blur', this.onBlur);
    const e = this.element;
    e.removeEventListener('pointerdown', this.onPointerDown);
    e.removeEventListener('pointermove', this.onPointerMove);
    e.removeEventListener('pointerup', this.onPointerUp);
    e.removeEventListener('pointercancel', this.onPointerUp);
    e.removeEventListener('wheel', this.onWheel);
  }

  /** Moves by held keys over `dt` seconds and applies looking; returns true if the camera moved. */
  update(dt: number): boolean {
    const c = this.camera;
    const dist = Math.max(c.distance(), 1e-3);
    const forward = c.forward();
    let moved = false;
    if (this.pendingYaw !== 0 || this.pendingPitch !== 0) {
      // Yaw about world up, pitch about the camera's right, never past straight up or down.
      let az = Math.atan2(forward[0]!, forward[2]!) - this.pendingYaw;
      let el = Math.asin(Math.max(-1, Math.min(1, forward[1]!))) - this.pendingPitch;
      el = Math.max(-Math.PI / 2 + 1e-3, Math.min(Math.PI / 2 - 1e-3, el));
      vec3.set(forward, Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az));
      this.pendingYaw = this.pendingPitch = 0;
      moved = true;
    }
    const move = [0, 0, 0];
    for (const k of this.held) {
      const m = MOVES[k];
      if (m) for (let i = 0; i < 3; i++) move[i]! += m[i]!;
    }
    const right = vec3.normalize(vec3.create(), vec3.cross(vec3.create(), forward, c.up));
    const step = this.speed * dt * (this.boost ? 4 : 1);
    if (step > 0 && (move[0] || move[1] || move[2])) {
      vec3.scaleAndAdd(c.position, c.position, forward, move[0]! * step);
      vec3.scaleAndAdd(c.position, c.position, right, move[1]! * step);
      vec3.scaleAndAdd(c.position, c.position, c.up, move[2]! * step);
      moved = true;
    }
    if (moved) {
      vec3.scaleAndAdd(c.target, c.position, forward, dist);
      c.update();
    }
    return moved;
  }

  private onKeyDown = (e: KeyboardEvent): void => {
    if (!this.enabled) return;
    this.boost = e.shiftKey;
    if (MOVES[e.code]) {
      this.held.add(e.code);
      e.preventDefault();
    }
  };

  private onKeyUp = (e: KeyboardEvent): void => {
    this.boost = e.shiftKey;
    this.held.delete(e.code);
  };

  private onBlur = (): void => {
    this.held.clear();
  };

  private onPointerDown = (e: PointerEvent): void => {
    if (!this.enabled || this.look) return;
    this.look = { id: e.pointerId, x: e.clientX, y: e.clientY };
    capture(this.element, e.pointerId, true);
  };

  private onPointerMove = (e: PointerEvent): void => {
    if (!this.look || this.look.id !== e.pointerId) return;
    this.pendingYaw += (e.clientX - this.look.x) * this.lookSpeed;
    this.pendingPitch += (e.clientY - this.look.y) * this.lookSpeed;
    this.look.x = e.clientX;
    this.look.y = e.clientY;
  };

  private onPointerUp = (e: PointerEvent): void => {
    if (this.look?.id === e.pointerId) this.look = null;
    capture(this.element, e.pointerId, false);
  };

  private onWheel = (e: WheelEvent): void => {
    if (!this.enabled) return;
    e.preventDefault();
    this.speed *= Math.exp(-e.deltaY * 0.001);
  };
}
