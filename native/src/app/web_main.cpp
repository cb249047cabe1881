// The web build of the twin: the same core, compiled by emscripten to WebGL2 (html5.h, no
// SDL on the web). The viewer page loads it for ?core=wasm, hands it the .valo bytes its TS
// bridge made in memory, and each frame the camera its controls moved; the twin draws into
// the page's canvas.
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "app/options.h"
#include "app/viewer.h"
#include "errors.h"
#include "format/valo_file.h"
#include "render/renderer.h"
#include "scene/animation_player.h"

namespace {

struct WebCore {
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
  std::unique_ptr<valo::Renderer> renderer;
  std::unique_ptr<valo::Viewer> viewer;
  /** Plays the content's clips as the page's player says (valo_pose). */
  std::unique_ptr<valo::AnimationPlayer> player;
  /** The clip and time the content shows: -1 for the stored pose. */
  int posedClip = -1;
  double posedTime = 0;
  std::string error;
};

WebCore core;

template <typename F>
int guarded(F&& f) {
  try {
    f();
    core.error.clear();
    return 0;
  } catch (const std::exception& e) {
    core.error = e.what();
    return 1;
  }
}

}  // namespace

extern "C" {

/** Makes a WebGL2 context on the canvas (a CSS selector) as the TS core makes its own. */
EMSCRIPTEN_KEEPALIVE int valo_create(const char* canvas, int compressTextures) {
  EmscriptenWebGLContextAttributes a;
  emscripten_webgl_init_context_attributes(&a);
  a.majorVersion = 2;
  a.minorVersion = 0;
  a.alpha = true;
  a.depth = true;
  a.stencil = false;  // valo draws without one, as the TS core's canvas
  a.antialias = false;
  a.premultipliedAlpha = true;
  a.preserveDrawingBuffer = true;
  core.context = emscripten_webgl_create_context(canvas, &a);
  if (core.context <= 0) {
    core.error = std::string(canvas) + ": this browser gave no WebGL2 context.";
    return 1;
  }
  emscripten_webgl_make_context_current(core.context);
  emscripten_webgl_enable_extension(core.context, "EXT_texture_filter_anisotropic");
  return guarded([compressTextures] {
    core.renderer = std::make_unique<valo::Renderer>("/shaders");
    core.renderer->compressTextures = compressTextures != 0;
    core.viewer = std::make_unique<valo::Viewer>();
  });
}

/** Replaces the content with a .valo scene; 0 on success, else see valo_error(). */
EMSCRIPTEN_KEEPALIVE int valo_load(const std::uint8_t* bytes, int length, const char* name, int width, int height) {
  return guarded([&] {
    std::vector<std::uint8_t> data(bytes, bytes + length);
    auto scene = valo::readValo(data, name);
    // The scene this one replaces gives its GPU memory back (as setContent in web/viewer.ts).
    // A failed read never gets here, so the scene on screen stays.
    if (core.viewer && core.viewer->content()) {
      emscripten_webgl_make_context_current(core.context);
      core.renderer->release(*core.viewer->content());
    }
    core.player.reset();
    valo::Scene& content = *scene;
    core.viewer = std::make_unique<valo::Viewer>();
    core.viewer->setContent(std::move(scene), width, height);
    core.player = std::make_unique<valo::AnimationPlayer>(content, content.clips);
    core.posedClip = -1;
  });
}

/**
 * Poses the content at `time` seconds of clip `clip` (an index into the scene's clips, in
 * the order the page's scene has them), or in its stored pose for -1; only when they change.
 */
EMSCRIPTEN_KEEPALIVE int valo_pose(int clip, double time) {
  return guarded([&] {
    if (!core.player || (clip == core.posedClip && (clip < 0 || time == core.posedTime))) return;
    const auto& clips = core.player->clips();
    if (clip >= static_cast<int>(clips.size())) throw valo::ValoError("NO_CLIP", "the page asked for clip " + std::to_string(clip) + " of " + std::to_string(clips.size()) + ".");
    if (clip < 0) core.player->stop();
    else {
      core.player->play(clips[static_cast<size_t>(clip)].get());
      core.player->pause();
      core.player->setTime(time);
      core.player->apply();
    }
    core.viewer->world.updateWorldMatrix();
    core.posedClip = clip;
    core.posedTime = time;
  });
}

EMSCRIPTEN_KEEPALIVE const char* valo_error() { return core.error.c_str(); }

/** The camera as the page's controls left it; matrices are made here, as in the TS core. */
EMSCRIPTEN_KEEPALIVE void valo_set_camera(double px, double py, double pz, double tx, double ty, double tz, double ux, double uy, double uz, double fov, double near,
                                          double far, int orthographic, double orthoHeight) {
  auto& c = core.viewer->camera;
  c.position = {static_cast<float>(px), static_cast<float>(py), static_cast<float>(pz)};
  c.target = {static_cast<float>(tx), static_cast<float>(ty), static_cast<float>(tz)};
  c.up = {static_cast<float>(ux), static_cast<float>(uy), static_cast<float>(uz)};
  c.fov = fov;
  c.near = near;
  c.far = far;
  c.projection = orthographic ? valo::Projection::Orthographic : valo::Projection::Perspective;
  c.orthoHeight = orthoHeight;
}

/** Mode by name (`wireframe` is Phong with the overlay), background, and the viewer's lights. */
EMSCRIPTEN_KEEPALIVE int valo_set_view(const char* mode, int overlay, double r, double g, double b, double ambient, double keyAzimuth, double keyElevation, int fileLights,
                                        int antialias, int shadows) {
  return guarded([&] {
    valo::applyMode(*core.renderer, mode);
    if (overlay) core.renderer->wireframe = true;
    core.renderer->antialias = antialias != 0;
    core.renderer->shadows = shadows != 0;
    core.renderer->background = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), 1.0f};
    core.viewer->setAmbient(ambient);
    core.viewer->setKeyLight(keyAzimuth, keyElevation);
    core.viewer->setFileLights(fileLights != 0);
  });
}

EMSCRIPTEN_KEEPALIVE int valo_render(int width, int height) {
  return guarded([&] {
    emscripten_webgl_make_context_current(core.context);
    core.renderer->render(core.viewer->world, core.viewer->camera, nullptr, width, height);
  });
}

/** Draw calls and triangles of the last frame, and GPU bytes, for the page's stats line. */
EMSCRIPTEN_KEEPALIVE double valo_stat(int which) {
  if (!core.renderer) return 0;
  switch (which) {
    case 0: return core.renderer->stats.drawCalls;
    case 1: return core.renderer->stats.triangles;
    default: return static_cast<double>(core.renderer->gpuBytes());
  }
}

}  // extern "C"
