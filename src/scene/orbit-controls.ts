import { vec3 } from 'gl-matrix';
import { capture } from './pointer-capture.js';
import type { Camera, Ray } from './camera.js';

export interface OrbitOptions {
  /** Fraction of the remaining motion carried into the next update: 0 stops at once. */
  damping?: number;
  /** Radians per CSS pixel of drag. */
  rotateSpeed?: number;
  /** Log-scale per wheel delta unit. */
  zoomSpeed?: number;
  minDistance?: number;
  maxDistance?: number;
  /** Zoom towards the point under the cursor rather than the target. */
  zoomToCursor?: boolean;
  /** Where keyboard events are read; defaults to the element. */
  keyTarget?: EventTarget;
}

const EPS = 1e-4;

/** Plane through the target facing the camera, hit by `ray`; the target when the ray is parallel. */
export function pointOnTargetPlane(camera: Camera, ray: Ray): vec3 {
  const n = camera.forward();
  const denom = vec3.dot(ray.direction, n);
  if (Math.abs(denom) < 1e-9) return vec3.clone(camera.target);
  const t = vec3.dot(vec3.subtract(vec3.create(), camera.target, ray.origin), n) / denom;
  return vec3.scaleAndAdd(vec3.create(), ray.origin, ray.direction, t);
}

/**
 * Orbit, pan and zoom around `camera.target`. Input accumulates; `update()` applies it,
 * easing out with damping. Mouse: left rotates, right or shift+left pans, middle or wheel
 * zooms (to the cursor). Touch: one finger rotates, two pinch and pan. Keys: arrows
 * rotate, shift+arrows pan, +/- zoom.
 */
export class OrbitControls {
  damping: number;
  rotateSpeed: number;
  zoomSpeed: number;
  minDistance: number;
  maxDistance: number;
  zoomToCursor: boolean;
  enabled = true;
  private pendingTheta = 0;
  private pendingPhi = 0;
  private pendingPan = vec3.create();
  private pendingZoom = 0;
  private zoomAnchor: vec3 | null = null;
  private pointers = new Map<number, { x: number; y: number }>();
  private mode: 'rotate' | 'pan' | 'zoom' | null = null;
  private pinch: { distance: number; x: number; y: number } | null = null;
  private readonly keyTarget: EventTarget;

  constructor(
    readonly camera: Camera,
    readonly element: HTMLElement,
    o: OrbitOptions = {},
  ) {
    this.damping = o.damping ?? 0.8;
    this.rotateSpeed = o.rotateSpeed ?? 0.005;
    this.zoomSpeed = o.zoomSpeed ?? 0.001;
    this.minDistance = o.minDistance ?? 1e-3;
    this.maxDistance = o.maxDistance ?? Infinity;
    this.zoomToCursor = o.zoomToCursor ?? true;
    this.keyTarget = o.keyTarget ?? element;
    element.style.touchAction = 'none';
    element.addEventListener('pointerdown', this.onPointerDown);
    element.addEventListener('pointermove', this.onPointerMove);
    element.addEventListener('pointerup', this.onPointerUp);
    element.addEventListener('pointercancel', this.onPointerUp);
    element.addEventListener('wheel', this.onWheel, { passive: false });
    element.addEventListener('contextmenu', this.onContextMenu);
    this.keyTarget.addEventListener('keydown', this.onKeyDown as EventListener);
  }

  dispose(): void {
    const e = this.element;
    e.removeEventListener('pointerdown', this.onPointerDown);
    e.removeEventListener('pointermove', this.onPointerMove);
    e.removeEventListener('pointerup', this.onPointerUp);
    e.removeEventListener('pointercancel', this.onPointerUp);
    e.removeEventListener('wheel', this.onWheel);
    e.removeEventListener('contextmenu', this.onContextMenu);
    this.keyTarget.removeEventListener('keydown', this.onKeyDown as EventListener);
  }

  /** Queue a rotation: azimuth about the up axis and elevation, in radians. */
  rotate(theta: number, phi: number): void {
    this.pendingTheta += theta;
    this.pendingPhi += phi;
  }

  /** Queue a pan by CSS pixels: the point under the cursor follows the cursor on the target plane. */
  panPixels(dx: number, dy: number): void {
    const c = this.camera;
    const height = this.element.clientHeight || 1;
    const worldPerPixel =
      c.projection === 'perspective'
        ? (2 * c.distance() * Math.tan((c.fov * Math.PI) / 360)) / height
        : c.orthoHeight / height;
    const forward = c.forward();
    const right = vec3.normalize(vec3.create(), vec3.cross(vec3.create(), forward, c.up));
    const up = vec3.cross(vec3.create(), right, forward);
    vec3.scaleAndAdd(this.pendingPan, this.pendingPan, right, -dx * worldPerPixel);
    vec3.scaleAndAdd(this.pendingPan, this.pendingPan, up, dy * worldPerPixel);
  }

  /** Queue a zoom: positive `amount` moves closer (log scale), towards `anchor` if given. */
  zoom(amount: number, anchor?: vec3): void {
    this.pendingZoom += amount;
    if (anchor) this.zoomAnchor = anchor;
  }

  /** Applies queued motion; returns true if the camera moved. */
  update(): boolean {
    const k = 1 - Math.min(Math.max(this.damping, 0), 0.99);
    const c = this.camera;
    const theta = this.pendingTheta * k;
    const phi = this.pendingPhi * k;
    const pan = vec3.scale(vec3.create(), this.pendingPan, k);
    const zoom = this.pendingZoom * k;
    const moved = Math.abs(theta) > 1e-7 || Math.abs(phi) > 1e-7 || vec3.length(pan) > 1e-9 || Math.abs(zoom) > 1e-7;
    this.pendingTheta -= theta;
    this.pendingPhi -= phi;
    vec3.subtract(this.pendingPan, this.pendingPan, pan);
    this.pendingZoom -= zoom;
    if (!moved) {
      this.pendingTheta = this.pendingPhi = this.pendingZoom = 0;
      vec3.zero(this.pendingPan);
      this.zoomAnchor = null;
      return false;
    }

    // Rotation in spherical coordinates about the target, Y up.
    const offset = vec3.subtract(vec3.create(), c.position, c.target);
    let radius = vec3.length(offset);
    let az = Math.atan2(offset[0]!, offset[2]!);
    let el = Math.acos(Math.min(1, Math.max(-1, offset[1]! / (radius || 1))));
    az -= theta;
    el = Math.min(Math.PI - EPS, Math.max(EPS, el - phi));
    vec3.set(offset, radius * Math.sin(el) * Math.sin(az), radius * Math.cos(el), radius * Math.sin(el) * Math.cos(az));
    vec3.add(c.position, c.target, offset);

    vec3.add(c.target, c.target, pan);
    vec3.add(c.position, c.position, pan);

    if (zoom !== 0) {
      const scale = Math.exp(-zoom);
      const clamped = Math.min(this.maxDistance, Math.max(this.minDistance, radius * scale)) / radius;
      const anchor = this.zoomToCursor && this.zoomAnchor ? this.zoomAnchor : c.target;
      // Scale position and target about the anchor: the anchor stays under the cursor.
      const p = vec3.subtract(vec3.create(), c.position, anchor);
      const t = vec3.subtract(vec3.create(), c.target, anchor);
      vec3.scaleAndAdd(c.position, anchor, p, clamped);
      vec3.scaleAndAdd(c.target, anchor, t, clamped);
      if (c.projection === 'orthographic') c.orthoHeight *= clamped;
      radius *= clamped;
    }
    c.update();
    return true;
  }

  private rect(): DOMRect {
    return this.element.getBoundingClientRect();
  }

  private onPointerDown = (e: PointerEvent): void => {
    if (!this.enabled) return;
    capture(this.element, e.pointerId, true);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (this.pointers.size === 2) {
      this.mode = null;
      this.pinch = this.pinchState();
    } else {
      this.mode = e.button === 2 || e.shiftKey || e.ctrlKey || e.metaKey ? 'pan' : e.button === 1 ? 'zoom' : 'rotate';
    }
  };

  private pinchState(): { distance: number; x: number; y: number } {
    const [a, b] = [...this.pointers.values()] as [{ x: number; y: number }, { x: number; y: number }];
    return { distance: Math.hypot(a.x - b.x, a.y - b.y), x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
  }

  private onPointerMove = (e: PointerEvent): void => {
    const last = this.pointers.get(e.pointerId);
    if (!last || !this.enabled) return;
    const dx = e.clientX - last.x;
    const dy = e.clientY - last.y;
    last.x = e.clientX;
    last.y = e.clientY;
    if (this.pointers.size >= 2 && this.pinch) {
      const now = this.pinchState();
      if (this.pinch.distance > 0 && now.distance > 0)
        this.zoom(Math.log(now.distance / this.pinch.distance), this.anchorAt(now.x, now.y));
      this.panPixels(now.x - this.pinch.x, now.y - this.pinch.y);
      this.pinch = now;
      return;
    }
    if (this.mode === 'rotate') this.rotate(dx * this.rotateSpeed, dy * this.rotateSpeed);
    else if (this.mode === 'pan') this.panPixels(dx, dy);
    else if (this.mode === 'zoom') this.zoom(-dy * this.zoomSpeed * 5);
  };

  private onPointerUp = (e: PointerEvent): void => {
    this.pointers.delete(e.pointerId);
    capture(this.element, e.pointerId, false);
    this.pinch = this.pointers.size === 2 ? this.pinchState() : null;
    if (this.pointers.size === 0) this.mode = null;
  };

  private anchorAt(clientX: number, clientY: number): vec3 {
    const r = this.rect();
    const ray = this.camera.screenRay(clientX - r.left, clientY - r.top, r.width || 1, r.height || 1);
    return pointOnTargetPlane(this.camera, ray);
  }

  private onWheel = (e: WheelEvent): void => {
    if (!this.enabled) return;
    e.preventDefault();
    // Lines and pages to pixels, roughly, so every device zooms at a similar rate.
    const delta = e.deltaY * (e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1);
    this.zoom(-delta * this.zoomSpeed, this.anchorAt(e.clientX, e.clientY));
  };

  private onContextMenu = (e: Event): void => e.preventDefault();

  private onKeyDown = (e: KeyboardEvent): void => {
    if (!this.enabled || e.altKey || e.ctrlKey || e.metaKey) return;
    const step = (5 * Math.PI) / 180;
    const px = 20;
    let handled = true;
    switch (e.key) {
      case 'ArrowLeft':
        e.shiftKey ? this.panPixels(-px, 0) : this.rotate(-step, 0);
        break;
      case 'ArrowRight':
        e.shiftKey ? this.panPixels(px, 0) : this.rotate(step, 0);
        break;
      case 'ArrowUp':
        e.shiftKey ? this.panPixels(0, -px) : this.rotate(0, -step);
        break;
      case 'ArrowDown':
        e.shiftKey ? this.panPixels(0, px) : this.rotate(0, step);
        break;
      case '+':
      case '=':
        this.zoom(0.2);
        break;
      case '-':
      case '_':
        this.zoom(-0.2);
        break;
      default:
        handled = false;
    }
    if (handled) e.preventDefault();
  };
}
