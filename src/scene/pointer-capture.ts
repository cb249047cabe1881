/**
 * Keeps drags alive when the pointer leaves the element. Synthetic or already-released
 * pointers make the browser throw; a drag without capture still works, so ignore that.
 */
export function capture(el: Element, pointerId: number, on: boolean): void {
  try {
    if (on) el.setPointerCapture(pointerId);
    else if (el.hasPointerCapture(pointerId)) el.releasePointerCapture(pointerId);
  } catch {
    /* no active pointer with that id */
  }
}
