#include "app/options.h"

#include <cmath>
#include <cstdlib>
#include <regex>

#include "errors.h"
#include "format/valo_file.h"
#ifndef __EMSCRIPTEN__
#include <fstream>

#include "fbx/assimp_scene.h"
#include "fbx/convert.h"
#include "fbx/fbx_check.h"
#endif

namespace valo {

RenderOptions parseRenderArgs(int argc, char** argv, bool needOutput) {
  RenderOptions o;
  auto value = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc) throw UsageError(flag + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-o" || a == "--out" || a == "--output") o.out = value(i, a);
    else if (a == "--size") {
      const std::string v = value(i, a);
      std::smatch m;
      if (!std::regex_match(v, m, std::regex("^(\\d{1,5})x(\\d{1,5})$"))) throw UsageError("--size is WIDTHxHEIGHT, for example 800x600");
      o.width = std::stoi(m[1]);
      o.height = std::stoi(m[2]);
      if (o.width < 1 || o.height < 1 || o.width > 8192 || o.height > 8192) throw UsageError("--size is WIDTHxHEIGHT, each 1 to 8192");
    } else if (a == "--camera") {
      o.camera = parseCamera(value(i, a));
      if (!o.camera) throw UsageError("--camera is px,py,pz,tx,ty,tz,fov (seven numbers)");
    } else if (a == "--mode") {
      o.mode = value(i, a);
      if (o.mode != "wireframe") lightingModeFromName(o.mode);
    } else if (a == "--background") {
      std::string v = value(i, a);
      if (!v.empty() && v[0] == '#') v = v.substr(1);
      if (!std::regex_match(v, std::regex("^[0-9a-fA-F]{6}$"))) throw UsageError("--background is a colour like #202428");
      const long c = std::stol(v, nullptr, 16);
      o.background = std::array<float, 4>{((c >> 16) & 255) / 255.0f, ((c >> 8) & 255) / 255.0f, (c & 255) / 255.0f, 1.0f};
    } else if (a == "--grid") o.grid = true;
    else if (a == "--no-antialias") o.antialias = false;
    else if (a == "--shadows") o.shadows = true;
    else if (a == "--no-shadows") o.shadows = false;
    else if (a == "--compress-textures") o.compressTextures = true;
    else if (a == "--triangle-ids") o.triangleIds = value(i, a);
    else if (a == "--clip") o.clip = value(i, a);
    else if (a == "--limit") {
      try {
        setLimits(o.limits, value(i, a));
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    }
    else if (a == "--time") {
      const std::string v = value(i, a);
      char* end = nullptr;
      const double t = std::strtod(v.c_str(), &end);
      if (v.empty() || *end || !std::isfinite(t)) throw UsageError("--time is seconds from the clip's start, for example 1.5");
      o.time = t;
    }
    else if (a == "--shaders") {
      const std::string v = value(i, a);
      o.shaders.clear();
      size_t start = 0;
      while (true) {
        const size_t comma = v.find(',', start);
        const std::string path = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (path.empty()) throw UsageError("--shaders is a comma-separated list of stage files, for example a.vert,a.tesc,a.tese,a.geom,a.frag");
        o.shaders.push_back(path);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    }
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown flag " + a);
    else o.files.push_back(a);
  }
  if (o.files.empty()) throw UsageError("give at least one model file");
  if (needOutput && o.out.empty()) throw UsageError("-o out.png is needed");
  return o;
}

void applyMode(Renderer& r, const std::string& mode) {
  r.wireframe = mode == "wireframe";
  r.mode = mode == "wireframe" ? LightingMode::Three : lightingModeFromName(mode);
}

std::vector<ShaderFile> loadStageFiles(const std::vector<std::string>& paths) {
  std::vector<ShaderFile> files;
  for (const auto& path : paths) {
    const auto slash = path.find_last_of("/\\");
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    try {
      stageFromFileName(name);
    } catch (const ValoError& e) {
      // The message starts with the base name; name the path as given instead.
      throw ValoError(e.code(), path + std::string(e.what()).substr(name.size()));
    }
    files.push_back({name, readTextFile(path)});
  }
  return files;
}

void applyStages(Renderer& r, const RenderOptions& o) {
  if (!o.shaders.empty()) r.setStages(loadStageFiles(o.shaders));
}

std::unique_ptr<Scene> loadSceneFile(const std::string& path, const Limits& limits) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "valo") return readValoFile(path);
#ifndef __EMSCRIPTEN__
  // FBX, by its extension or its first bytes, goes to ufbx (fbx/convert.h); other formats to Assimp.
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> head(4096);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in ? head.size() : in.gcount()));
  if (ext == "fbx" || sniffFbx(head.data(), head.size(), false) != FbxKind::Other) return loadFbxScene(path, limits);
  return loadAssimpScene(path);
#else
  throw ValoError("FORMAT", path + ": the web build reads .valo scenes, which the page's TS bridge makes.");
#endif
}

std::unique_ptr<Scene> loadContent(const std::vector<std::string>& files, const Limits& limits) {
  auto content = std::make_unique<Scene>(files.size() == 1 ? files[0] : "scene");
  for (const auto& f : files) {
    auto scene = loadSceneFile(f, limits);
    for (auto& c : scene->clips) content->clips.push_back(std::move(c));
    scene->clips.clear();
    content->add(std::move(scene));
  }
  return content;
}

const Clip* chooseClip(const AnimationPlayer& player, const RenderOptions& o) {
  if (!o.clip) return player.clip();
  if (const Clip* c = player.find(*o.clip)) return c;
  std::string names;
  for (const auto& c : player.clips()) names += std::string(names.empty() ? "" : ", ") + "\"" + c->name + "\"";
  throw ValoError("NO_CLIP", "no clip named \"" + *o.clip + "\"; " + (names.empty() ? "the scene has no clips." : "its clips are " + names + "."));
}

}  // namespace valo
