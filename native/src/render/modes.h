// Mirrors src/render/modes.ts: how surfaces are shaded; the value is MODE in shaders/modes.glsl.
#pragma once
#include <string>

namespace valo {

enum class LightingMode { Phong = 0, Gouraud = 1, Blinn = 2, Unlit = 3, Normals = 4, Uv = 5, Three = 6 };

/** `phong`, `gouraud`, …, as the TS core names them. */
const char* modeName(LightingMode m);
/** The mode of that name; throws ValoError for other names. */
LightingMode lightingModeFromName(const std::string& name);

}  // namespace valo
