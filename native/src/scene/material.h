// Mirrors src/scene/material.ts: Phong parameters and maps; colours are linear RGB 0..1.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/texture.h"

namespace valo {

/** An image for a material map, before it is on the GPU: RGBA8, top row first. */
struct TextureSource {
  std::string name = "texture";
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
  /** Levels 1 and down to 1×1 when the file carries them (.valo); otherwise the GPU builds the chain. */
  std::vector<std::vector<std::uint8_t>> mipLevels;
  ColorSpace colorSpace = ColorSpace::Srgb;
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
};

enum class MapSlot { Diffuse, Normal, Specular, Emissive, Opacity, Bump };

struct Material {
  Material() : id(nextId()) {}
  /** Creation order, which sorts the draw list as the TS core's material ids do. */
  const int id;
  std::string name = "material";
  glm::vec3 ambient{0.8f};
  glm::vec3 diffuse{0.8f};
  glm::vec3 specular{0.5f};
  glm::vec3 emissive{0.0f};
  float shininess = 32;
  float opacity = 1;
  bool doubleSided = false;
  /** Shows only the shadows on it, as black of this opacity, and only while the renderer draws shadows (SHADOW_CATCHER). */
  bool shadowCatcher = false;
  std::map<MapSlot, std::shared_ptr<TextureSource>> maps;
  /** Drawn after opaque objects, back to front, with blending. */
  bool transparent() const { return opacity < 1 || maps.count(MapSlot::Opacity) > 0 || shadowCatcher; }

 private:
  static int nextId() {
    static int next = 1;
    return next++;
  }
};

}  // namespace valo
