#include "fbx/convert.h"

#include <ufbx.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <string_view>
#include <unordered_map>

#include <glm/gtc/matrix_transform.hpp>

#include "errors.h"
#include "fbx/limits.h"
#include "fbx/axes.h"
#include "fbx/fbx_check.h"
#include "fbx/textures.h"
#include "fbx/weld.h"
#include "image/decode.h"

namespace valo {

namespace {

std::string str(const ufbx_string& s) { return std::string(s.data, s.length); }

/** ufbx's frees its scene when the converter is done with it, thrown out of or not. */
struct SceneDeleter {
  void operator()(ufbx_scene* s) const { ufbx_free_scene(s); }
};
using UfbxScene = std::unique_ptr<ufbx_scene, SceneDeleter>;

float srgbToLinear(double c) {
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}
glm::vec3 linear(const ufbx_vec3& c) { return {srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z)}; }

glm::mat4 toGlm(const ufbx_matrix& m) {
  glm::mat4 out(1.0f);
  for (int c = 0; c < 4; ++c) {
    out[c][0] = static_cast<float>(m.cols[c].x);
    out[c][1] = static_cast<float>(m.cols[c].y);
    out[c][2] = static_cast<float>(m.cols[c].z);
  }
  return out;
}

bool isIdentity(const ufbx_matrix& m) {
  static const double id[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  for (int i = 0; i < 12; ++i)
    if (std::abs(m.v[i] - id[i]) > 1e-12) return false;
  return true;
}

/**
 * A property the element itself states, not its template's default: FBXLoader reads only
 * what the object carries, so a material without a Diffuse of its own is white there too.
 */
const ufbx_prop* own(const ufbx_props& props, std::string_view name) {
  for (size_t i = 0; i < props.props.count; ++i) {
    const ufbx_prop& p = props.props.data[i];
    if (p.flags & UFBX_PROP_FLAG_SYNTHETIC) continue;
    if (std::string_view(p.name.data, p.name.length) == name) return &p;
  }
  return nullptr;
}

/** The first value of a child of an object's node in the file, as a number; ufbx keeps the tree (retain_dom). */
std::optional<double> domValue(const ufbx_element& e, const char* name) {
  const ufbx_dom_node* n = e.dom_node ? ufbx_dom_find(e.dom_node, name) : nullptr;
  if (!n || !n->values.count) return std::nullopt;
  const ufbx_dom_value& v = n->values.data[0];
  return v.type == UFBX_DOM_VALUE_NUMBER ? std::optional<double>(v.value_float) : std::nullopt;
}

struct MeshDeleter {
  void operator()(ufbx_mesh* m) const { ufbx_free_mesh(m); }
};
using UfbxMesh = std::unique_ptr<ufbx_mesh, MeshDeleter>;

/**
 * The subdivision src/fbx/subdivide.ts applies, by the same rule: Smoothness 2 or 3 with
 * preview levels above zero and a boundary rule set (ZBrush's legacy rule 0 means the cage),
 * at most 4 levels; rule 1 keeps boundary corners sharp, rule 2 only the boundary edges.
 * Null for a plain polygon mesh, a skinned or blend-shaped one, or where ufbx cannot
 * subdivide it (the cage is drawn).
 */
UfbxMesh subdivided(const ufbx_mesh* m) {
  // As the TS bridge: not a mesh that bones or blend shapes move.
  if (m->skin_deformers.count || m->blend_deformers.count) return nullptr;
  const auto smoothness = domValue(m->element, "Smoothness");
  const ufbx_prop* sp = own(m->props, "Smoothness");
  const double smooth = smoothness ? *smoothness : (sp ? sp->value_real : 0);
  const double levels = domValue(m->element, "PreviewDivisionLevels").value_or(0);
  const double rule = domValue(m->element, "BoundaryRule").value_or(0);
  if (!(smooth >= 2) || !(levels >= 1) || rule == 0) return nullptr;
  ufbx_subdivide_opts opts{};
  opts.boundary = rule == 2 ? UFBX_SUBDIVISION_BOUNDARY_SHARP_NONE : UFBX_SUBDIVISION_BOUNDARY_SHARP_CORNERS;
  opts.ignore_normals = true;
  ufbx_error error{};
  return UfbxMesh(ufbx_subdivide_mesh(m, static_cast<size_t>(std::min(levels, 4.0)), &opts, &error));
}

/** The file's axes from GlobalSettings, as src/fbx/axes.ts reads them (FBX's defaults where unstated). */
glm::mat4 fileAxes(const ufbx_scene* s) {
  const ufbx_props& g = s->settings.props;
  auto get = [&](const char* name, int64_t def) {
    const ufbx_prop* p = own(g, name);
    return p ? p->value_int : def;
  };
  return axisConversion(get("UpAxis", 1), get("UpAxisSign", 1), get("FrontAxis", 2), get("FrontAxisSign", 1), get("CoordAxis", 0), get("CoordAxisSign", 1));
}

struct Converter {
  const ufbx_scene* scene;
  std::string dir;
  std::string file;
  std::map<const ufbx_material*, std::shared_ptr<Material>> materials;
  std::map<std::string, std::shared_ptr<TextureSource>> textures;
  std::shared_ptr<Material> fallback;  // FBXLoader's material for a mesh that has none
  std::shared_ptr<Material> unassigned;  // valo's for polygons whose index names no material
  Limits limits;
  /** What the meshes and textures built so far hold, against the limits. */
  std::uint64_t vertices = 0, triangles = 0, textureBytes = 0;

  std::vector<std::uint8_t> readTexture(const ufbx_texture* t, std::string& shownAs) {
    const ufbx_blob* embedded = t->content.size ? &t->content : (t->video && t->video->content.size ? &t->video->content : nullptr);
    if (embedded) {
      const auto* b = static_cast<const std::uint8_t*>(embedded->data);
      return {b, b + embedded->size};
    }
    // The relative path beside the model, then the path as written, then the absolute one.
    std::string refused;
    for (const ufbx_string* s : {&t->relative_filename, &t->filename, &t->absolute_filename}) {
      if (!s->length) continue;
      if (shownAs.empty()) shownAs = baseName(str(*s));
      if (auto found = findTextureBeside(dir, str(*s), &refused)) {
        shownAs = found->name;
        return std::move(found->bytes);
      }
    }
    const std::string what = shownAs.empty() ? str(t->name) : shownAs;
    if (!refused.empty()) throw ValoError("FBX_TEXTURE_MISSING", what + ": " + refused + " was not read: " + TEXTURE_FOLDER_RULE);
    throw ValoError("FBX_TEXTURE_MISSING", what + ": texture not found beside the model");
  }

  std::shared_ptr<TextureSource> texture(const ufbx_texture* t, ColorSpace space) {
    // A layered texture draws its first layer, as FBXLoader takes it.
    if (t && t->type == UFBX_TEXTURE_LAYERED && t->layers.count) t = t->layers.data[0].texture;
    if (!t) return nullptr;
    const std::string key = std::to_string(t->element_id) + (space == ColorSpace::Srgb ? "#srgb" : "#linear");
    if (auto it = textures.find(key); it != textures.end()) return it->second;
    std::string name = t->content.size ? baseName(str(t->relative_filename).empty() ? str(t->filename) : str(t->relative_filename)) : "";
    RawImage image;
    try {
      std::string shown;
      const auto bytes = readTexture(t, shown);
      if (name.empty()) name = shown;
      // The decoded bytes of all the textures, from each header before it is decoded.
      const auto [w, h] = declaredImageSize(bytes.data(), bytes.size());
      textureBytes += w * h * 4;
      within("textureBytes", textureBytes, limits.textureBytes, file + ": the decoded bytes of its textures");
      image = decodeImage(bytes.data(), bytes.size(), name.empty() ? str(t->name) : name, limits);
    } catch (const std::exception& e) {  // ValoError, and I/O errors of the image file
      std::cerr << "valo: warning: " << file << ": " << e.what() << "; a checker is shown instead.\n";
      image = missingTextureChecker();
    }
    auto s = std::make_shared<TextureSource>();
    s->name = name.empty() ? str(t->name) : name;
    s->width = image.width;
    s->height = image.height;
    s->pixels = std::move(image.data);
    s->colorSpace = space;
    // FBXLoader: WrapModeU 0 repeats, anything else clamps.
    s->wrapS = t->wrap_u == UFBX_WRAP_REPEAT ? Wrap::Repeat : Wrap::Clamp;
    s->wrapT = t->wrap_v == UFBX_WRAP_REPEAT ? Wrap::Repeat : Wrap::Clamp;
    textures[key] = s;
    return s;
  }

  /** A material as FBXLoader's parseParameters reads it, then as src/fbx/convert-materials.ts converts it. */
  std::shared_ptr<Material> material(const ufbx_material* m) {
    if (auto it = materials.find(m); it != materials.end()) return it->second;
    const ufbx_props& p = m->props;
    auto color = [&](const char* primary, const char* fallbackName, glm::vec3 def) {
      if (const ufbx_prop* x = own(p, primary)) return linear(x->value_vec3);
      // FBXLoader takes the *Color form only when it is typed as a colour (Blender writes it
      // so); ufbx gives Color and ColorRGB one type, which FBXLoader tells apart for Specular only.
      if (const ufbx_prop* x = own(p, fallbackName); x && x->type == UFBX_PROP_COLOR) return linear(x->value_vec3);
      return def;
    };
    const std::string shading = lowerCase(str(m->shading_model_name));
    const bool lambert = shading == "lambert";
    auto out = std::make_shared<Material>();
    out->name = m->name.length ? str(m->name) : "material";
    // three.js's MeshPhongMaterial defaults: white, specular 0x111111, shininess 30.
    out->diffuse = color("Diffuse", "DiffuseColor", glm::vec3(1.0f));
    out->ambient = out->diffuse;
    const glm::vec3 specularDefault(srgbToLinear(17.0 / 255.0));
    out->specular = lambert ? glm::vec3(0.0f) : color("Specular", "SpecularColor", specularDefault);
    const ufbx_prop* ef = own(p, "EmissiveFactor");
    out->emissive = color("Emissive", "EmissiveColor", glm::vec3(0.0f)) * (ef ? static_cast<float>(ef->value_real) : 1.0f);
    const ufbx_prop* sh = own(p, "Shininess");
    out->shininess = lambert ? 1.0f : (sh ? static_cast<float>(sh->value_real) : 30.0f);
    // Blender's rule, as FBXLoader has it: 1 - TransparencyFactor, else Opacity, else opaque.
    const ufbx_prop* tf = own(p, "TransparencyFactor");
    double opacity = 1 - (tf ? tf->value_real : 0);
    if (opacity == 1 || opacity == 0) {
      const ufbx_prop* op = own(p, "Opacity");
      opacity = op ? op->value_real : 1;
    }
    out->opacity = opacity < 1 ? static_cast<float>(opacity) : 1.0f;
    // Maps by the property the texture is connected to, as FBXLoader names them.
    for (size_t i = 0; i < m->textures.count; ++i) {
      const ufbx_material_texture& mt = m->textures.data[i];
      const std::string prop = str(mt.material_prop);
      std::optional<MapSlot> slot;
      ColorSpace space = ColorSpace::Srgb;
      if (prop == "DiffuseColor" || prop == "Maya|TEX_color_map") slot = MapSlot::Diffuse;
      else if (prop == "NormalMap" || prop == "Maya|TEX_normal_map") slot = MapSlot::Normal, space = ColorSpace::Linear;
      else if (prop == "Bump") slot = MapSlot::Bump, space = ColorSpace::Linear;
      else if (prop == "SpecularColor") slot = MapSlot::Specular;
      else if (prop == "EmissiveColor") slot = MapSlot::Emissive;
      else if (prop == "TransparentColor" || prop == "TransparencyFactor") slot = MapSlot::Opacity, space = ColorSpace::Linear;
      if (!slot || out->maps.count(*slot)) continue;
      if (auto t = texture(mt.texture, space)) out->maps[*slot] = t;
    }
    materials[m] = out;
    return out;
  }

  std::shared_ptr<Material> defaultMaterial() {
    if (!fallback) {
      fallback = std::make_shared<Material>();
      fallback->name = "default";
      fallback->diffuse = fallback->ambient = glm::vec3(srgbToLinear(0.8));
      fallback->specular = glm::vec3(srgbToLinear(17.0 / 255.0));
      fallback->shininess = 30;
    }
    return fallback;
  }

  /**
   * The mesh as valo draws it: triangulated corners welded by exact equality of every
   * attribute, one submesh per material in the order materials are first used. Skinned
   * meshes are in the pose the file stores, in their node's space.
   */
  std::shared_ptr<Mesh> mesh(const ufbx_node* node, const ufbx_mesh* m, bool deform = true) {
    const bool uv = m->vertex_uv.exists;
    const bool color = m->vertex_color.exists;
    const bool normals = m->vertex_normal.exists;
    // A subdivided mesh's vertices are new ones, which the file's deformers do not name.
    const ufbx_skin_deformer* skin = deform && m->skin_deformers.count ? m->skin_deformers.data[0] : nullptr;
    const bool blend = deform && m->blend_deformers.count > 0;
    const size_t floats = 6 + (uv ? 2 : 0) + (color ? 4 : 0);
    // Held to the limits from what ufbx read, before valo builds its buffers for them.
    vertices += m->num_indices;
    triangles += m->num_triangles;
    within("vertices", vertices, limits.vertices, file + ": the polygon corners of its meshes (each may become a vertex)");
    within("triangles", triangles, limits.triangles, file + ": the triangles of its meshes");
    auto out = std::make_shared<Mesh>();
    out->name = str(node->name);
    Geometry& g = *out->geometry;
    meshLayout(g, uv, color);

    const ufbx_material_list& list = node->materials.count ? node->materials : m->materials;
    std::vector<std::shared_ptr<Material>> mats;
    for (size_t i = 0; i < list.count; ++i) mats.push_back(list.data[i] ? material(list.data[i]) : nullptr);

    // The skinned pose: each corner's vertex through its bones, then back into the node's space.
    const glm::mat4 worldToNode = glm::inverse(toGlm(node->node_to_world));
    std::vector<glm::mat4> skinned;
    std::vector<glm::mat3> skinnedNormals;  // once a vertex, not once a corner
    if (skin) {
      skinned.resize(m->num_vertices);
      skinnedNormals.resize(m->num_vertices);
      for (size_t v = 0; v < m->num_vertices; ++v) {
        skinned[v] = worldToNode * toGlm(ufbx_get_skin_vertex_matrix(skin, v, &node->geometry_to_world));
        skinnedNormals[v] = glm::mat3(glm::transpose(glm::inverse(skinned[v])));
      }
    }

    // Triangles grouped by their material slot, each slot's in the order the faces come.
    std::vector<std::vector<float>> corners;  // per used slot: floats per corner
    std::map<int, size_t> slotOf;
    std::vector<int> slotMaterial;
    std::vector<std::uint32_t> tri(m->max_face_triangles * 3);
    std::vector<float> corner(floats);
    for (size_t f = 0; f < m->faces.count; ++f) {
      const ufbx_face face = m->faces.data[f];
      if (face.num_indices >= 3 && tri.size() < (face.num_indices - 2) * 3) tri.resize((face.num_indices - 2) * 3);
      const uint32_t n = face.num_indices >= 3 ? ufbx_triangulate_face(tri.data(), tri.size(), m, face) : 0;
      if (!n) continue;
      int mi = m->face_material.count ? static_cast<int>(m->face_material.data[f]) : 0;
      if (mi < 0 || mi >= static_cast<int>(mats.size()) || !mats[mi]) mi = -1;
      auto [it, inserted] = slotOf.try_emplace(mi, corners.size());
      if (inserted) corners.emplace_back(), slotMaterial.push_back(mi);
      std::vector<float>& into = corners[it->second];
      glm::vec3 flat(0.0f, 0.0f, 1.0f);
      if (!normals) {
        const auto pos = [&](uint32_t ix) { const ufbx_vec3 p = ufbx_get_vertex_vec3(&m->vertex_position, ix); return glm::vec3(p.x, p.y, p.z); };
        for (uint32_t t = 0; t < n && flat == glm::vec3(0.0f, 0.0f, 1.0f); ++t) {
          const glm::vec3 c = glm::cross(pos(tri[t * 3 + 1]) - pos(tri[t * 3]), pos(tri[t * 3 + 2]) - pos(tri[t * 3]));
          if (glm::length(c) > 0) flat = glm::normalize(c);
        }
      }
      for (uint32_t k = 0; k < n * 3; ++k) {
        const uint32_t ix = tri[k];
        const ufbx_vec3 p = ufbx_get_vertex_vec3(&m->vertex_position, ix);
        glm::vec3 pos(p.x, p.y, p.z);
        if (blend) {
          // Blend shapes at the weights the file stores, in the base positions as the TS bridge has them.
          for (size_t b = 0; b < m->blend_deformers.count; ++b) {
            const ufbx_vec3 o = ufbx_get_blend_vertex_offset(m->blend_deformers.data[b], m->vertex_indices.data[ix]);
            pos += glm::vec3(o.x, o.y, o.z);
          }
        }
        glm::vec3 nrm = flat;
        if (normals) {
          const ufbx_vec3 q = ufbx_get_vertex_vec3(&m->vertex_normal, ix);
          nrm = glm::vec3(q.x, q.y, q.z);
        }
        if (skin) {
          const std::uint32_t v = m->vertex_indices.data[ix];
          pos = glm::vec3(skinned[v] * glm::vec4(pos, 1.0f));
          const glm::vec3 sn = skinnedNormals[v] * nrm;
          if (glm::length(sn) > 0) nrm = glm::normalize(sn);
        }
        size_t o = 0;
        corner[o++] = pos.x, corner[o++] = pos.y, corner[o++] = pos.z;
        corner[o++] = nrm.x, corner[o++] = nrm.y, corner[o++] = nrm.z;
        if (uv) {
          const ufbx_vec2 t = ufbx_get_vertex_vec2(&m->vertex_uv, ix);
          corner[o++] = static_cast<float>(t.x), corner[o++] = static_cast<float>(t.y);
        }
        if (color) {
          // FBXLoader keeps RGB, turned linear; alpha is 1.
          const ufbx_vec4 c = ufbx_get_vertex_vec4(&m->vertex_color, ix);
          corner[o++] = srgbToLinear(c.x), corner[o++] = srgbToLinear(c.y), corner[o++] = srgbToLinear(c.z), corner[o++] = 1.0f;
        }
        into.insert(into.end(), corner.begin(), corner.end());
      }
    }
    if (corners.empty()) return nullptr;

    // Weld, keyed by the corner's bytes.
    std::unordered_map<std::string, std::uint32_t> seen;
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    for (size_t s = 0; s < corners.size(); ++s) {
      const std::vector<float>& c = corners[s];
      const auto start = static_cast<std::int64_t>(indices.size());
      for (size_t i = 0; i < c.size(); i += floats) {
        std::string key(reinterpret_cast<const char*>(&c[i]), floats * sizeof(float));
        auto [it, inserted] = seen.try_emplace(std::move(key), static_cast<std::uint32_t>(vertices.size() / floats));
        if (inserted) {
          vertices.insert(vertices.end(), c.begin() + static_cast<std::ptrdiff_t>(i), c.begin() + static_cast<std::ptrdiff_t>(i + floats));
          g.bounds.expand({c[i], c[i + 1], c[i + 2]});
        }
        indices.push_back(it->second);
      }
      const int mi = slotMaterial[s];
      std::shared_ptr<Material> mat;
      if (mi >= 0) mat = mats[mi];
      else if (mats.empty()) mat = defaultMaterial();
      // FBXLoader draws a model with one material with it alone, whatever the polygons' indices.
      else if (mats.size() == 1 && mats[0]) mat = mats[0];
      else {
        // FBXLoader gives such polygons a new MeshPhongMaterial: white, specular 0x111111, shininess 30.
        if (!unassigned) {
          unassigned = std::make_shared<Material>();
          unassigned->name = "default";
          unassigned->diffuse = unassigned->ambient = glm::vec3(1.0f);
          unassigned->specular = glm::vec3(srgbToLinear(17.0 / 255.0));
          unassigned->shininess = 30;
        }
        mat = unassigned;
      }
      auto found = std::find(out->materials.begin(), out->materials.end(), mat);
      const int slot = static_cast<int>(found - out->materials.begin());
      if (found == out->materials.end()) out->materials.push_back(mat);
      out->submeshes.push_back({start, static_cast<std::int64_t>(indices.size()) - start, slot});
    }
    packGeometry(g, vertices, floats, indices);
    return out;
  }

  /**
   * three.js places a directional or spot light one unit up its own Y axis before FBXLoader
   * applies the file's transform (the light's default position), so the TS bridge has them
   * there, with their children; the twin does the same, to show the same light.
   */
  static glm::mat4 aimedLightOffset(const ufbx_light* l) {
    const ufbx_prop* type = own(l->props, "LightType");
    const int64_t t = type ? type->value_int : 0;
    return t == 1 || t == 2 ? glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) : glm::mat4(1.0f);
  }

  /** A light as FBXLoader's createLight makes it, then as src/fbx/convert-lights.ts converts it. */
  static std::optional<Light> light(const ufbx_node* node, const ufbx_light* l) {
    const ufbx_props& p = l->props;
    auto real = [&](const char* name, double def) {
      const ufbx_prop* x = own(p, name);
      return x ? x->value_real : def;
    };
    Light out;
    const ufbx_prop* c = own(p, "Color");
    out.color = c ? glm::dvec3(linear(c->value_vec3)) : glm::dvec3(1.0);
    // FBXLoader's intensity is in three.js's physical units; valo's are π times those (src/fbx/convert-lights.ts).
    out.intensity = real("Intensity", 100) / 100 / M_PI;
    if (const ufbx_prop* on = own(p, "CastLightOnObject"); on && on->value_int == 0) out.intensity = 0;
    // three.js's decay of 1, which FBXLoader gives point and spot lights; its window is not kept.
    out.attenuation = glm::vec3(0, 1, 0);
    // three aims directional and spot lights at the origin; valo wants that direction in the node's space.
    const glm::mat4 world = toGlm(node->node_to_world) * aimedLightOffset(l);
    const glm::vec3 toOrigin = -glm::vec3(world[3]);
    out.direction = {0, 0, -1};
    if (glm::length(toOrigin) > 0 && std::abs(glm::determinant(glm::mat3(world))) > 0) {
      const glm::vec3 d = glm::inverse(glm::mat3(world)) * toOrigin;
      if (glm::length(d) > 0) out.direction = glm::normalize(d);
    }
    const ufbx_prop* type = own(p, "LightType");
    switch (type ? type->value_int : 0) {
      case 1: out.kind = LightKind::Directional; break;
      case 2: {
        out.kind = LightKind::Spot;
        double outer = 60, penumbra = 0;
        const ufbx_prop* o = own(p, "OuterAngle");
        const ufbx_prop* i = own(p, "InnerAngle");
        if (o) {
          outer = o->value_real;
          if (i) penumbra = std::max(0.0, 1 - i->value_real / outer);
        } else if (i) outer = i->value_real;
        out.outerAngle = static_cast<float>(outer);
        out.innerAngle = static_cast<float>(outer * (1 - penumbra));
        break;
      }
      default: out.kind = LightKind::Point; break;
    }
    // FBXLoader's castShadow: the attribute's own CastShadows of 1 (no template), directional and spot lights.
    const ufbx_prop* shadows = own(p, "CastShadows");
    out.castShadow = shadows && shadows->value_int == 1 && (out.kind == LightKind::Directional || out.kind == LightKind::Spot);
    return out;
  }

  /** A camera as FBXLoader's createCamera makes it; orthographic ones it leaves out. */
  static std::optional<CameraInfo> camera(const ufbx_camera* c) {
    const ufbx_props& p = c->props;
    const ufbx_prop* type = own(p, "CameraProjectionType");
    if (type && type->value_int == 1) return std::nullopt;
    CameraInfo out;
    const ufbx_prop* nearPlane = own(p, "NearPlane");
    const ufbx_prop* farPlane = own(p, "FarPlane");
    out.near = nearPlane ? static_cast<float>(nearPlane->value_real / 1000) : 1.0f;
    out.far = farPlane ? static_cast<float>(farPlane->value_real / 1000) : 1000.0f;
    const ufbx_prop* fov = own(p, "FieldOfView");
    out.fov = fov ? static_cast<float>(fov->value_real) : 45.0f;
    if (const ufbx_prop* focal = own(p, "FocalLength"); focal && focal->value_real > 0) {
      // three's setFocalLength on a 35 mm film gauge, over the file's aspect (1 where it has none).
      const ufbx_prop* w = own(p, "AspectWidth");
      const ufbx_prop* h = own(p, "AspectHeight");
      const double aspect = w && h && h->value_real != 0 ? w->value_real / h->value_real : 1;
      const double filmHeight = 35 / std::max(aspect, 1.0);
      out.fov = static_cast<float>(2 * std::atan(0.5 * filmHeight / focal->value_real) * 180 / M_PI);
    }
    return out;
  }

  void fill(Node& out, const ufbx_node* n) {
    // Each node's world as ufbx evaluates it (inherit modes included), relative to its parent's.
    auto toD = [](const ufbx_matrix& m) {
      glm::dmat4 d(1.0);
      for (int c = 0; c < 4; ++c) d[c] = glm::dvec4(m.cols[c].x, m.cols[c].y, m.cols[c].z, c == 3 ? 1 : 0);
      return d;
    };
    const glm::dmat4 local = n->parent && !n->parent->is_root ? glm::inverse(toD(n->parent->node_to_world)) * toD(n->node_to_world) : toD(n->node_to_parent);
    out.matrix = glm::mat4(local) * (n->light ? aimedLightOffset(n->light) : glm::mat4(1.0f));
    // The model's Casts Shadows and Receive Shadows, else its template's: the FBX SDK's default is true.
    out.castShadow = ufbx_find_int(&n->props, "Casts Shadows", 1) != 0;
    out.receiveShadow = ufbx_find_int(&n->props, "Receive Shadows", 1) != 0;
    if (n->mesh) {
      const bool skinned = n->mesh->skin_deformers.count > 0;
      UfbxMesh smooth = subdivided(n->mesh);
      auto m = smooth ? mesh(n, smooth.get(), false) : mesh(n, n->mesh);
      if (m && !skinned && !isIdentity(n->geometry_to_node)) {
        // The geometric transform draws through a child, as the TS bridge does where it must.
        auto offset = std::make_unique<Node>(str(n->name) + " (geometric transform)");
        offset->matrix = toGlm(n->geometry_to_node);
        offset->mesh = m;
        offset->castShadow = out.castShadow;
        offset->receiveShadow = out.receiveShadow;
        out.add(std::move(offset));
      } else if (m) {
        out.mesh = m;
      }
    }
    if (n->attrib_type == UFBX_ELEMENT_NURBS_SURFACE && n->attrib) {
      // NURBS surfaces at the file's Step per knot span, as src/fbx/nurbs.ts tessellates them.
      const auto* surface = reinterpret_cast<const ufbx_nurbs_surface*>(n->attrib);
      ufbx_tessellate_surface_opts opts{};
      ufbx_error error{};
      UfbxMesh t(ufbx_tessellate_nurbs_surface(surface, &opts, &error));
      if (t) {
        if (auto m = mesh(n, t.get(), false)) {
          if (surface->material && m->materials.size() == 1 && m->materials[0] == fallback) m->materials[0] = material(surface->material);
          auto offset = std::make_unique<Node>(str(n->name) + " (geometric transform)");
          offset->matrix = toGlm(n->geometry_to_node);
          offset->mesh = m;
          offset->castShadow = out.castShadow;
          offset->receiveShadow = out.receiveShadow;
          out.add(std::move(offset));
        }
      }
    }
    if (n->light) out.light = light(n, n->light);
    if (n->camera) out.camera = camera(n->camera);
    for (size_t i = 0; i < n->children.count; ++i) {
      const ufbx_node* c = n->children.data[i];
      auto child = std::make_unique<Node>(str(c->name));
      fill(*child, c);
      out.add(std::move(child));
    }
  }
};

}  // namespace

std::unique_ptr<Scene> loadFbxScene(const std::uint8_t* data, std::size_t size, const std::string& file, const std::string& dir,
                                    const Limits& limits) {
  ufbx_load_opts opts{};
  // Textures are read by the converter, beside the model; nothing else outside the file.
  opts.load_external_files = false;
  opts.ignore_missing_external_files = true;
  // The file's own nodes, for what ufbx reads only in part (a mesh's subdivision fields).
  opts.retain_dom = true;
  // Nodes nest at most as deep as the TS reader allows; deeper is a damaged file, not a stack overflow.
  opts.node_depth_limit = kMaxFbxHierarchyDepth;
  // ufbx's own memory, held to the inflated-bytes budget each: a compressed gigabyte index
  // or a deflate bomb ends in UFBX_ERROR_MEMORY_LIMIT, not in an exhausted machine.
  within("inputBytes", size, limits.inputBytes, file + ": the file's bytes");
  opts.temp_allocator.memory_limit = static_cast<size_t>(limits.inflatedBytes / 2);
  opts.result_allocator.memory_limit = static_cast<size_t>(limits.inflatedBytes / 2);
  ufbx_error error{};
  UfbxScene s(ufbx_load_memory(data, size, &opts, &error));
  if (!s) {
    const std::string what = str(error.description) + (error.info_length ? std::string(" (") + error.info + ")" : "");
    if (error.type == UFBX_ERROR_NODE_DEPTH_LIMIT) {
      throw ValoError("FBX_DAMAGED", file + ": models nest more than " + std::to_string(kMaxFbxHierarchyDepth) + " deep (their parent links may form a chain through the whole file). Export the file again.");
    }
    const bool damaged = error.type == UFBX_ERROR_TRUNCATED_FILE || error.type == UFBX_ERROR_BAD_INDEX;
    if (error.type == UFBX_ERROR_MEMORY_LIMIT || error.type == UFBX_ERROR_ALLOCATION_LIMIT) {
      throw ValoError("FBX_LIMIT", file + ": reading it would take more than the inflatedBytes limit of " + std::to_string(limits.inflatedBytes) +
                                       " bytes (" + what + "), so valo stopped before allocating for it. " + raiseLimit("inflatedBytes"));
    }
    if (error.type == UFBX_ERROR_UNRECOGNIZED_FILE_FORMAT) {
      throw ValoError("FBX_NOT_FBX", file + ": this is not an FBX file (" + what + "). Open an .fbx file exported by a 3D tool.");
    }
    throw ValoError(damaged ? "FBX_DAMAGED" : "FBX_PARSE", file + ": the file could not be read: " + what + ". It may be damaged or cut short; export it again, or convert it with `npx valo convert`.");
  }
  Converter c{s.get(), dir, file, {}, {}, nullptr, nullptr, limits};
  auto scene = std::make_unique<Scene>(file);
  // The file's root carries the axis conversion, as in the TS bridge; no unit scaling.
  auto root = std::make_unique<Node>(file);
  root->matrix = fileAxes(s.get());
  for (size_t i = 0; i < s->root_node->children.count; ++i) {
    const ufbx_node* n = s->root_node->children.data[i];
    auto child = std::make_unique<Node>(str(n->name));
    c.fill(*child, n);
    root->add(std::move(child));
  }
  // FBXLoader lights the scene with the file's GlobalSettings AmbientColor where it is not black.
  if (const ufbx_vec3 a = s->settings.ambient_color; a.x != 0 || a.y != 0 || a.z != 0) {
    auto ambient = std::make_unique<Node>("");
    ambient->light = Light{LightKind::Ambient, glm::dvec3(linear(a)), 1 / M_PI};
    root->add(std::move(ambient));
  }
  scene->add(std::move(root));
  scene->updateWorldMatrix();
  return scene;
}

std::unique_ptr<Scene> loadFbxScene(const std::string& path, const Limits& limits) {
  const std::string file = baseName(path);
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || !std::filesystem::is_regular_file(path, ec)) throw ValoError("FILE_READ", file + ": cannot open the file (" + path + ").");
  // Held to the limit before it is read.
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) within("inputBytes", size, limits.inputBytes, file + ": the file's bytes");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ValoError("FILE_READ", file + ": cannot read the file (" + path + ").");
  const auto slash = path.find_last_of("/\\");
  return loadFbxScene(bytes.data(), bytes.size(), file, slash == std::string::npos ? "." : path.substr(0, slash), limits);
}

}  // namespace valo
