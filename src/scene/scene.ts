import { Node } from './node.js';
import { emptyBounds, transformBounds, unionBounds, type Bounds } from './bounds.js';

/** The root of a node tree. */
export class Scene extends Node {
  constructor(name = 'scene') {
    super({ name });
  }

  /** World-space box around every visible mesh; updates world matrices first. */
  bounds(): Bounds {
    this.updateWorldMatrix();
    const b = emptyBounds();
    this.traverse((n) => {
      if (!n.visible) return false;
      if (n.mesh) unionBounds(b, transformBounds(n.mesh.geometry.bounds, n.worldMatrix));
    });
    return b;
  }
}
