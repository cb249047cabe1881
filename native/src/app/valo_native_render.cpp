// valo-native-render <file.valo|file.fbx>… -o out.png [--size WxH] [--camera …] [--mode …] [--shaders a.vert,…]
//                    [--clip NAME] [--time SECONDS]
// Headless: a surfaceless EGL context (Mesa llvmpipe without a GPU) and a framebuffer
// object, with the framing and lights of `npx valo render`. Exit codes as there: 0 ok,
// 1 the model or a stage file could not be loaded or drawn (a shader error names its file
// and line), 2 bad usage.
#include <csignal>
#include <filesystem>
#include <iostream>

#include "app/options.h"
#include "errors.h"
#include "gl/egl_context.h"
#include "gl/framebuffer.h"
#include "image/decode.h"

static const char* kUsage =
    "usage: valo-native-render <file.valo|file.fbx>... -o out.png [--size 800x600] [--camera px,py,pz,tx,ty,tz,fov]\n"
    "                          [--mode three|phong|gouraud|blinn|unlit|normals|uv|wireframe] [--background #rrggbb]\n"
    "                          [--no-antialias]   without 4x multisample antialiasing (on by default)\n"
    "                          [--shadows]   the key light's shadows, on the model and the ground under it\n"
    "                          [--shaders a.vert,a.tesc,a.tese,a.geom,a.frag]   stage files in place of the mode's shaders\n"
    "                                                 (the extension picks the stage; --mode still sets MODE)\n"
    "                          [--triangle-ids ids.png]   also writes which triangle covers each pixel\n"
    "                          [--compress-textures]   colour maps block-compressed, S3TC or ETC2 (lossy)\n"
    "                          [--clip NAME] [--time SECONDS]   the pose of a clip at a time from its start\n"
    "                          [--limit name=value,...]   budgets on what a file may ask for: inputBytes, inflatedBytes,\n"
    "                                                     vertices, triangles, texturePixels, textureBytes (fbx/limits.h)\n";

int main(int argc, char** argv) {
  using namespace valo;
  RenderOptions o;
  try {
    o = parseRenderArgs(argc, argv, true);
  } catch (const std::exception& e) {
    std::cerr << "valo-native-render: " << e.what() << "\n" << kUsage;
    return 2;
  }
  // A file written over an input would destroy it: refuse, as `valo render` does.
  for (const std::string& out : {o.out, o.triangleIds}) {
    std::vector<std::string> inputs = o.files;
    inputs.insert(inputs.end(), o.shaders.begin(), o.shaders.end());
    for (const std::string& in : inputs) {
      std::error_code ec;
      if (!out.empty() && std::filesystem::equivalent(out, in, ec)) {
        std::cerr << "valo-native-render: " << out << " is one of the render's own inputs; valo will not write over it\n";
        return 2;
      }
    }
  }
  // Past a file-size limit, writes then fail with EFBIG (and writePng says so) instead of
  // killing the process with a partial file left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    EglContext context;
    Renderer renderer;
    applyMode(renderer, o.mode);
    applyStages(renderer, o);
    if (o.background) renderer.background = *o.background;
    renderer.compressTextures = o.compressTextures;
    renderer.antialias = o.antialias;
    renderer.shadows = o.shadows.value_or(false);
    Viewer viewer;
    viewer.fixed = o.camera;
    // Several files overlay at their own origins, as in the viewer.
    auto content = loadContent(o.files, o.limits);
    Scene& scene = *content;
    viewer.setContent(std::move(content), o.width, o.height);
    // Framed at rest, as the page frames a scene before it poses it.
    if (o.clip || o.time) {
      AnimationPlayer player(scene, scene.clips);
      const Clip* clip = chooseClip(player, o);
      if (!clip) throw ValoError("NO_CLIP", o.files[0] + ": --clip and --time pose a clip, and the scene has none.");
      player.play(clip);
      player.pause();
      player.setTime(o.time.value_or(0));
      player.apply();
      viewer.world.updateWorldMatrix();
      std::cerr << "clip \"" << clip->name << "\" at " << player.time() << " s\n";
    }
    Framebuffer target(o.width, o.height);
    renderer.render(viewer.world, viewer.camera, &target);
    const auto pixels = target.readPixels();
    writePng(o.out, pixels.data(), o.width, o.height);
    if (!o.triangleIds.empty()) {
      renderer.renderTriangleIds(viewer.world, viewer.camera, target);
      const auto ids = target.readPixels();
      writePng(o.triangleIds, ids.data(), o.width, o.height);
    }
    std::cerr << o.out << ": " << o.width << "x" << o.height << ", " << renderer.stats.drawCalls << " draws, " << renderer.stats.triangles << " triangles\n";
    return 0;
  } catch (const ValoError& e) {
    std::cerr << "valo-native-render: " << e.what() << "\n";
    return 1;
  }
}
