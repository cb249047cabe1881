import { describe, expect, test } from 'vitest';
import { vec3 } from 'gl-matrix';
import { Camera, FlyControls, OrbitControls } from 'valo';

function element(): HTMLDivElement {
  const el = document.createElement('div');
  el.style.cssText = 'position:fixed;left:0;top:0;width:400px;height:300px';
  el.tabIndex = 0;
  document.body.appendChild(el);
  return el;
}

const pointer = (el: Element, type: string, x: number, y: number, o: PointerEventInit = {}) =>
  el.dispatchEvent(
    new PointerEvent(type, {
      clientX: x,
      clientY: y,
      pointerId: 1,
      bubbles: true,
      button: 0,
      buttons: 1,
      pointerType: 'mouse',
      ...o,
    }),
  );

const settle = (c: { update(): boolean }) => {
  for (let i = 0; i < 200 && c.update(); i++);
};

describe('orbit controls', () => {
  test('dragging left to right orbits around the target at a constant distance', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0], aspect: 4 / 3 });
    const c = new OrbitControls(camera, el, { damping: 0 });
    pointer(el, 'pointerdown', 200, 150);
    pointer(el, 'pointermove', 300, 150);
    pointer(el, 'pointerup', 300, 150);
    expect(c.update()).toBe(true);
    expect(camera.distance()).toBeCloseTo(5, 5);
    expect(camera.position[0]).toBeLessThan(-1); // camera swung to -X: the scene turns right
    expect(camera.position[1]).toBeCloseTo(0, 5);
    expect(Array.from(camera.target)).toEqual([0, 0, 0]);
    // 100 px at 0.005 rad/px = 0.5 rad.
    expect(Math.atan2(camera.position[0]!, camera.position[2]!)).toBeCloseTo(-0.5, 5);
  });

  test('damping eases the same total motion over several updates', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0] });
    const c = new OrbitControls(camera, el, { damping: 0.8 });
    pointer(el, 'pointerdown', 0, 0);
    pointer(el, 'pointermove', 100, 0);
    pointer(el, 'pointerup', 100, 0);
    c.update();
    const firstStep = Math.atan2(camera.position[0]!, camera.position[2]!);
    expect(firstStep).toBeCloseTo(-0.1, 5);
    settle(c);
    expect(Math.atan2(camera.position[0]!, camera.position[2]!)).toBeCloseTo(-0.5, 3);
  });

  test('vertical drag changes elevation and stops short of the poles', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0] });
    const c = new OrbitControls(camera, el, { damping: 0 });
    pointer(el, 'pointerdown', 0, 0);
    pointer(el, 'pointermove', 0, 2000);
    c.update();
    expect(camera.position[1]).toBeGreaterThan(4.99);
    expect(camera.position[2]).toBeGreaterThanOrEqual(0); // did not flip over the pole
    pointer(el, 'pointermove', 0, -4000);
    c.update();
    expect(camera.position[1]).toBeLessThan(-4.99);
    expect(Number.isFinite(camera.viewMatrix[0]!)).toBe(true);
  });

  test('right-drag pans: target and camera move together', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0], fov: 45 });
    const c = new OrbitControls(camera, el, { damping: 0 });
    pointer(el, 'pointerdown', 200, 150, { button: 2, buttons: 2 });
    pointer(el, 'pointermove', 100, 150, { button: 2, buttons: 2 });
    c.update();
    // Dragging left moves the view right; the point under the cursor follows it on the target plane.
    const worldPerPixel = (2 * 5 * Math.tan((45 * Math.PI) / 360)) / 300;
    expect(camera.target[0]).toBeCloseTo(100 * worldPerPixel, 4);
    expect(camera.position[0]).toBeCloseTo(camera.target[0]!, 6);
    expect(camera.distance()).toBeCloseTo(5, 6);
  });

  test('the wheel zooms towards the point under the cursor', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0], aspect: 400 / 300 });
    const c = new OrbitControls(camera, el, { damping: 0 });
    // Centre: straight in.
    el.dispatchEvent(
      new WheelEvent('wheel', { deltaY: -200, clientX: 200, clientY: 150, bubbles: true, cancelable: true }),
    );
    c.update();
    expect(camera.distance()).toBeCloseTo(5 * Math.exp(-0.2), 4);
    expect(camera.target[0]).toBeCloseTo(0, 6);
    // Off-centre: the world point under the cursor stays under it.
    const ray = camera.screenRay(350, 60, 400, 300);
    const t = -ray.origin[2]! / ray.direction[2]!;
    const p = vec3.scaleAndAdd(vec3.create(), ray.origin, ray.direction, t);
    el.dispatchEvent(
      new WheelEvent('wheel', { deltaY: -300, clientX: 350, clientY: 60, bubbles: true, cancelable: true }),
    );
    c.update();
    const ndc = camera.project(p);
    expect(((ndc[0]! + 1) / 2) * 400).toBeCloseTo(350, 3);
    expect(((1 - ndc[1]!) / 2) * 300).toBeCloseTo(60, 3);
    expect(camera.target[0]).toBeGreaterThan(0);
  });

  test('keys rotate, pan and zoom', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0] });
    const c = new OrbitControls(camera, el, { damping: 0 });
    el.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true }));
    c.update();
    expect(Math.atan2(camera.position[0]!, camera.position[2]!)).toBeCloseTo((-5 * Math.PI) / 180, 5);
    el.dispatchEvent(new KeyboardEvent('keydown', { key: '+', bubbles: true }));
    c.update();
    expect(camera.distance()).toBeCloseTo(5 * Math.exp(-0.2), 5);
    const before = vec3.clone(camera.target);
    el.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowUp', shiftKey: true, bubbles: true }));
    c.update();
    expect(vec3.distance(before, camera.target)).toBeGreaterThan(0);
  });

  test('two-finger pinch zooms in', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0] });
    const c = new OrbitControls(camera, el, { damping: 0 });
    const touch = (type: string, id: number, x: number) =>
      el.dispatchEvent(
        new PointerEvent(type, { clientX: x, clientY: 150, pointerId: id, pointerType: 'touch', bubbles: true }),
      );
    touch('pointerdown', 11, 150);
    touch('pointerdown', 12, 250);
    touch('pointermove', 12, 350); // fingers spread from 100 to 200 px apart
    c.update();
    expect(camera.distance()).toBeCloseTo(5 / 2, 1);
    touch('pointerup', 11, 150);
    touch('pointerup', 12, 350);
  });

  test('dispose removes every listener', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0] });
    const c = new OrbitControls(camera, el, { damping: 0 });
    c.dispose();
    pointer(el, 'pointerdown', 0, 0);
    pointer(el, 'pointermove', 100, 0);
    expect(c.update()).toBe(false);
  });
});

describe('fly controls', () => {
  test('W moves forward, D strafes right, Shift is faster, and dragging looks around', () => {
    const el = element();
    const camera = new Camera({ position: [0, 0, 5], target: [0, 0, 0] });
    const f = new FlyControls(camera, el, { speed: 2 });
    el.dispatchEvent(new KeyboardEvent('keydown', { code: 'KeyW', bubbles: true }));
    f.update(0.5);
    expect(camera.position[2]).toBeCloseTo(4, 5);
    expect(camera.distance()).toBeCloseTo(5, 5); // target stays ahead at the same distance
    el.dispatchEvent(new KeyboardEvent('keyup', { code: 'KeyW', bubbles: true }));
    el.dispatchEvent(new KeyboardEvent('keydown', { code: 'KeyD', shiftKey: true, bubbles: true }));
    f.update(0.25);
    expect(camera.position[0]).toBeCloseTo(2, 5);
    el.dispatchEvent(new KeyboardEvent('keyup', { code: 'KeyD', bubbles: true }));
    expect(f.update(1)).toBe(false);

    pointer(el, 'pointerdown', 100, 100);
    pointer(el, 'pointermove', 100 + Math.PI / 2 / 0.004, 100); // a quarter turn right
    f.update(0);
    const fwd = camera.forward();
    expect(fwd[0]).toBeCloseTo(1, 3);
    expect(fwd[2]).toBeCloseTo(0, 3);
    pointer(el, 'pointerup', 0, 0);
    f.dispose();
  });
});
