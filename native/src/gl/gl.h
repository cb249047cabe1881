// One GL header for both builds: desktop OpenGL 4.5 core through libepoxy, and WebGL2
// (OpenGL ES 3.0) through emscripten. The core uses only calls both have, so the same
// source runs on each; tessellation and geometry stages exist on the desktop only.
#pragma once
#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#define VALO_GLES 1
#else
#include <epoxy/gl.h>
#endif
