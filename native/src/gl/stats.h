// Mirrors src/gl/stats.ts: real GL calls made, counted by the state cache.
#pragma once

namespace valo {

struct GLStats {
  int drawCalls = 0;
  int triangles = 0;
  int programBinds = 0;
  int vertexArrayBinds = 0;
  int bufferBinds = 0;
  int textureBinds = 0;
  int framebufferBinds = 0;
  int uniformUploads = 0;
  int bufferUploads = 0;
  int stateChanges = 0;
  int glCalls = 0;
  /** Calls the cache skipped because nothing would change. */
  int skipped = 0;
};

}  // namespace valo
