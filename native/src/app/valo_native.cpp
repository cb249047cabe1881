// valo-native <file.fbx|file.valo>…: the interactive twin in an SDL2 window on OpenGL 4.5.
// .fbx (and what else Assimp reads) comes through Assimp, .valo directly. The keys and the
// mouse are the viewer page's: left drag orbits, right or shift drag pans, the wheel zooms
// to the cursor, 1-6 pick Phong, Gouraud, Blinn-Phong, unlit, normals, UV and 7 wireframe,
// E the edges overlay, F flies (WASD, Q/E, Shift), R resets, Esc quits.
// --frames N and --screenshot out.png run it unattended (tests, SDL_VIDEODRIVER=offscreen).
#include <SDL2/SDL.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "app/options.h"
#include "errors.h"
#include "gl/framebuffer.h"
#include "image/decode.h"
#include "scene/orbit_controls.h"

namespace {

const char* kUsage =
    "usage: valo-native <file.fbx|file.valo>... [--size 1280x720] [--camera px,py,pz,tx,ty,tz,fov] [--mode three|phong|gouraud|...]\n"
    "                   [--background #rrggbb] [--shaders a.vert,a.tesc,a.tese,a.geom,a.frag] [--frames N] [--screenshot out.png]\n"
    "                   [--compress-textures]   colour maps block-compressed, S3TC or ETC2 (lossy)\n"
    "                   [--no-shadows]   without the key light's shadows (on by default, as on the viewer page)\n"
    "                   [--clip NAME] [--time SECONDS]   play that clip (else the first), or hold it at that time\n"
    "keys: left drag orbits, right/shift drag pans, wheel zooms, 1-8 modes, E edges, F fly (WASD Q/E), R reset, Esc quits\n"
    "      Space plays and pauses the clip, , and . step a frame, C the next clip, L the loop mode\n";

const char* const kModes[] = {"three", "phong", "gouraud", "blinn", "unlit", "normals", "uv", "wireframe"};

const char* keyName(SDL_Keycode k) {
  switch (k) {
    case SDLK_LEFT: return "ArrowLeft";
    case SDLK_RIGHT: return "ArrowRight";
    case SDLK_UP: return "ArrowUp";
    case SDLK_DOWN: return "ArrowDown";
    case SDLK_PLUS: case SDLK_EQUALS: case SDLK_KP_PLUS: return "+";
    case SDLK_MINUS: case SDLK_KP_MINUS: return "-";
    case SDLK_w: return "KeyW";
    case SDLK_a: return "KeyA";
    case SDLK_s: return "KeyS";
    case SDLK_d: return "KeyD";
    case SDLK_q: return "KeyQ";
    case SDLK_e: return "KeyE";
    case SDLK_PAGEUP: return "PageUp";
    case SDLK_PAGEDOWN: return "PageDown";
    default: return "";
  }
}

struct Window {
  SDL_Window* window = nullptr;
  SDL_GLContext context = nullptr;
  ~Window() {
    if (context) SDL_GL_DeleteContext(context);
    if (window) SDL_DestroyWindow(window);
    SDL_Quit();
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace valo;
  RenderOptions o;
  int frames = -1;
  std::string screenshot;
  try {
    // Our own flags first; the rest are valo-native-render's.
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if ((a == "--frames" || a == "--screenshot") && i + 1 >= argc) throw UsageError(a + " needs a value");
      if (a == "--frames") frames = std::max(1, std::atoi(argv[++i]));
      else if (a == "--screenshot") screenshot = argv[++i];
      else rest.push_back(argv[i]);
    }
    const bool sized = std::find_if(rest.begin(), rest.end(), [](char* s) { return std::string(s) == "--size"; }) != rest.end();
    o = parseRenderArgs(static_cast<int>(rest.size()), rest.data(), false);
    if (!sized) o.width = 1280, o.height = 720;
  } catch (const std::exception& e) {
    std::cerr << "valo-native: " << e.what() << "\n" << kUsage;
    return 2;
  }

  Window w;
  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    std::cerr << "valo-native: SDL could not start video (" << SDL_GetError() << "). Without a display, run it under xvfb-run, or use valo-native-render.\n";
    return 1;
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 4);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 5);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 0);  // valo draws without one, as the TS core's canvas
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  w.window = SDL_CreateWindow("valo-native", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.width, o.height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
  if (!w.window || !(w.context = SDL_GL_CreateContext(w.window))) {
    std::cerr << "valo-native: no OpenGL 4.5 core window (" << SDL_GetError() << ").\n";
    return 1;
  }
  SDL_GL_SetSwapInterval(1);

  try {
    Renderer renderer;
    applyMode(renderer, o.mode);
    applyStages(renderer, o);
    if (o.background) renderer.background = *o.background;
    renderer.compressTextures = o.compressTextures;
    renderer.antialias = o.antialias;
    renderer.shadows = o.shadows.value_or(true);
    Viewer viewer;
    viewer.fixed = o.camera;
    int width = o.width, height = o.height;
    SDL_GL_GetDrawableSize(w.window, &width, &height);
    auto content = loadContent(o.files, o.limits);
    Scene& scene = *content;
    viewer.setContent(std::move(content), width, height);
    // The scene's clip plays as it opens, as on the page; --time holds a pose instead.
    AnimationPlayer player(scene, scene.clips);
    if (const Clip* clip = chooseClip(player, o)) {
      player.play(clip);
      if (o.time) {
        player.pause();
        player.setTime(*o.time);
      }
    }
    const char* const kLoops[] = {"repeat", "once", "pingpong"};
    double shownTime = std::nan("");
    OrbitControls orbit(viewer.camera);
    FlyControls fly(viewer.camera);
    std::string mode = o.mode;
    bool overlay = false;
    auto title = [&] {
      std::string t = "valo-native: " + (o.files.size() == 1 ? o.files[0] : std::to_string(o.files.size()) + " files") + " (" + mode + (overlay ? " + edges" : "") +
                      (fly.enabled ? ", flying" : "") + ")";
      if (const Clip* c = player.clip()) t += " - " + c->name + (player.playing ? "" : ", paused") + ", " + kLoops[static_cast<int>(player.loop)];
      SDL_SetWindowTitle(w.window, t.c_str());
    };
    title();
    auto last = std::chrono::steady_clock::now();
    for (int frame = 0; frames < 0 || frame < frames; ++frame) {
      SDL_Event e;
      bool quit = false;
      while (SDL_PollEvent(&e)) {
        const bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
        switch (e.type) {
          case SDL_QUIT: quit = true; break;
          case SDL_MOUSEBUTTONDOWN:
            orbit.pointerDown(e.button.button == SDL_BUTTON_RIGHT ? PointerButton::Right : e.button.button == SDL_BUTTON_MIDDLE ? PointerButton::Middle : PointerButton::Left, shift,
                              e.button.x, e.button.y);
            break;
          case SDL_MOUSEBUTTONUP: orbit.pointerUp(); break;
          case SDL_MOUSEMOTION:
            if (fly.enabled && (e.motion.state & SDL_BUTTON_LMASK)) fly.look(e.motion.xrel, e.motion.yrel);
            else orbit.pointerMove(e.motion.x, e.motion.y, height);
            break;
          case SDL_MOUSEWHEEL: {
            int mx = 0, my = 0;
            SDL_GetMouseState(&mx, &my);
            int ww = 1, wh = 1;
            SDL_GetWindowSize(w.window, &ww, &wh);
            // One wheel notch is about 100 pixels of a browser's wheel delta.
            orbit.wheel(-e.wheel.y * 100.0, mx, my, ww, wh);
            break;
          }
          case SDL_KEYDOWN: {
            const SDL_Keycode k = e.key.keysym.sym;
            if (k == SDLK_ESCAPE) quit = true;
            else if (k >= SDLK_1 && k <= SDLK_8) {
              mode = kModes[k - SDLK_1];
              applyMode(renderer, mode);
              if (overlay) renderer.wireframe = true;
              title();
            } else if (k == SDLK_e && !fly.enabled) {
              overlay = !overlay;
              renderer.wireframe = overlay || mode == "wireframe";
              title();
            } else if (k == SDLK_f) {
              fly.enabled = !fly.enabled;
              orbit.enabled = !fly.enabled;
              fly.speed = std::max(boundsRadius(viewer.content()->worldBounds()), 1e-3);
              title();
            } else if (k == SDLK_r) viewer.home(width, height);
            else if (k == SDLK_SPACE && player.clip()) {
              if (player.playing) player.pause();
              else player.play();
              title();
            } else if ((k == SDLK_COMMA || k == SDLK_PERIOD) && player.clip()) {
              player.pause();
              const double fps = player.clip()->frameRate;
              const double step = (k == SDLK_COMMA ? -1 : 1) / fps;
              player.setTime(std::round(player.time() * fps) / fps + step);
              title();
            } else if (k == SDLK_c && player.clips().size() > 1) {
              const auto& clips = player.clips();
              size_t i = 0;
              while (i < clips.size() && clips[i].get() != player.clip()) ++i;
              player.play(clips[(i + 1) % clips.size()].get());
              title();
            } else if (k == SDLK_l && player.clip()) {
              player.loop = static_cast<LoopMode>((static_cast<int>(player.loop) + 1) % 3);
              title();
            }
            else if (fly.enabled) fly.keyDown(keyName(k), shift);
            else orbit.key(keyName(k), shift, height);
            break;
          }
          case SDL_KEYUP: fly.keyUp(keyName(e.key.keysym.sym), (SDL_GetModState() & KMOD_SHIFT) != 0); break;
          default: break;
        }
      }
      if (quit) break;
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::min(std::chrono::duration<double>(now - last).count(), 0.1);
      last = now;
      if (fly.enabled) fly.update(dt);
      else orbit.update();
      // Posed again only when the pose changes: a held pose is not deformed every frame.
      if (player.clip() && (player.playing || player.time() != shownTime)) {
        player.update(dt);
        shownTime = player.time();
      }
      SDL_GL_GetDrawableSize(w.window, &width, &height);
      renderer.render(viewer.world, viewer.camera, nullptr, width, height);
      if (!screenshot.empty() && frames > 0 && frame == frames - 1) {
        std::vector<std::uint8_t> raw(static_cast<size_t>(width) * height * 4), out(raw.size());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
        const size_t row = static_cast<size_t>(width) * 4;
        for (int y = 0; y < height; ++y) std::copy_n(raw.begin() + static_cast<long>(y * row), row, out.begin() + static_cast<long>((height - 1 - y) * row));
        writePng(screenshot, out.data(), width, height);
      }
      SDL_GL_SwapWindow(w.window);
    }
    return 0;
  } catch (const ValoError& e) {
    std::cerr << "valo-native: " << e.what() << "\n";
    return 1;
  }
}
