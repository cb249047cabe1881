/** Real GL calls made, counted by the state cache. Calls it skipped as redundant are not here. */
export interface GLStats {
  drawCalls: number;
  triangles: number;
  programBinds: number;
  vertexArrayBinds: number;
  bufferBinds: number;
  textureBinds: number;
  framebufferBinds: number;
  uniformUploads: number;
  bufferUploads: number;
  stateChanges: number;
  /** Every real GL call counted above, plus clears and uploads. */
  glCalls: number;
  /** Binds, state changes and uniform uploads the cache skipped because nothing would change. */
  skipped: number;
}

export function createStats(): GLStats {
  return {
    drawCalls: 0,
    triangles: 0,
    programBinds: 0,
    vertexArrayBinds: 0,
    bufferBinds: 0,
    textureBinds: 0,
    framebufferBinds: 0,
    uniformUploads: 0,
    bufferUploads: 0,
    stateChanges: 0,
    glCalls: 0,
    skipped: 0,
  };
}

export function resetStats(s: GLStats): void {
  Object.assign(s, createStats());
}
