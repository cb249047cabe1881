import { Node } from './node.js';
import type { Bounds } from './bounds.js';
import type { Clip } from './clip.js';

/** The root of a node tree. */
export class Scene extends Node {
  /** The animation clips of what was loaded into it; an AnimationPlayer plays them. */
  clips: Clip[] = [];

  constructor(name = 'scene') {
    super({ name });
  }

  /** World-space box around every visible mesh; updates world matrices first. */
  bounds(): Bounds {
    this.updateWorldMatrix();
    return this.worldBounds();
  }
}
