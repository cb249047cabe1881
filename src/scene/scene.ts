import { Node } from './node.js';
import type { Bounds } from './bounds.js';

/** The root of a node tree. */
export class Scene extends Node {
  constructor(name = 'scene') {
    super({ name });
  }

  /** World-space box around every visible mesh; updates world matrices first. */
  bounds(): Bounds {
    this.updateWorldMatrix();
    return this.worldBounds();
  }
}
