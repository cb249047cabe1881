#include "format/valo_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "errors.h"

namespace valo {

namespace {

using json = nlohmann::json;
constexpr std::uint8_t kMagic[8] = {0x56, 0x41, 0x4c, 0x4f, 0x00, 0x0d, 0x0a, 0x1a};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kHeader = 32;
constexpr std::uint32_t kAlign = 16;

std::uint32_t u32(const std::vector<std::uint8_t>& b, size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 | static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

struct Reader {
  const std::string& file;
  const std::uint8_t* bin;
  std::uint64_t binLength;

  [[noreturn]] void fail(const std::string& code, const std::string& why) const { throw ValoError(code, file + ": " + why); }

  std::pair<const std::uint8_t*, size_t> view(const json& v, const std::string& what) const {
    if (!v.is_object() || !v["offset"].is_number_unsigned() || !v["length"].is_number_unsigned()) fail("VALO_RANGE", what + " points outside the binary chunk.");
    const std::uint64_t offset = v["offset"], length = v["length"];
    if (offset + length > binLength || offset % kAlign) fail("VALO_RANGE", what + " points outside the binary chunk.");
    return {bin + offset, static_cast<size_t>(length)};
  }
  const json& list(const json& doc, const char* key) const {
    if (!doc.contains(key) || !doc[key].is_array()) fail("VALO_JSON", std::string("\"") + key + "\" is missing or not a list.");
    return doc[key];
  }
  double num(const json& x, const std::string& what) const {
    if (!x.is_number() || !std::isfinite(x.get<double>())) fail("VALO_JSON", what + " is not a number.");
    return x.get<double>();
  }
  glm::vec3 rgb(const json& x, const std::string& what) const {
    if (!x.is_array() || x.size() != 3) fail("VALO_JSON", what + " is not an RGB triple.");
    return {static_cast<float>(num(x[0], what)), static_cast<float>(num(x[1], what)), static_cast<float>(num(x[2], what))};
  }
  glm::dvec3 drgb(const json& x, const std::string& what) const {
    if (!x.is_array() || x.size() != 3) fail("VALO_JSON", what + " is not an RGB triple.");
    return {num(x[0], what), num(x[1], what), num(x[2], what)};
  }
  glm::vec3 vec3(const json& x, glm::vec3 fallback) const {
    if (!x.is_array()) return fallback;
    for (size_t i = 0; i < 3 && i < x.size(); ++i) fallback[static_cast<int>(i)] = static_cast<float>(num(x[i], "a vector component"));
    return fallback;
  }
};

GLenum attributeType(const std::string& t) {
  if (t == "float") return GL_FLOAT;
  if (t == "half") return GL_HALF_FLOAT;
  if (t == "byte") return GL_BYTE;
  if (t == "ubyte") return GL_UNSIGNED_BYTE;
  if (t == "short") return GL_SHORT;
  if (t == "ushort") return GL_UNSIGNED_SHORT;
  if (t == "int") return GL_INT;
  if (t == "uint") return GL_UNSIGNED_INT;
  return 0;
}

Wrap wrap(const json& j) {
  const std::string w = j.is_string() ? j.get<std::string>() : "repeat";
  return w == "clamp" ? Wrap::Clamp : w == "mirror" ? Wrap::Mirror : Wrap::Repeat;
}

const std::pair<const char*, MapSlot> kSlots[] = {{"diffuse", MapSlot::Diffuse}, {"normal", MapSlot::Normal}, {"bump", MapSlot::Bump},
                                                  {"specular", MapSlot::Specular}, {"emissive", MapSlot::Emissive}, {"opacity", MapSlot::Opacity}};

}  // namespace

bool isValoFile(const std::vector<std::uint8_t>& b) { return b.size() >= 8 && std::memcmp(b.data(), kMagic, 8) == 0; }

std::unique_ptr<Scene> readValo(const std::vector<std::uint8_t>& bytes, const std::string& file) {
  Reader r{file, nullptr, 0};
  if (bytes.size() < kHeader || !isValoFile(bytes)) {
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), kMagic, 4) == 0) {
      r.fail("VALO_DAMAGED", "the .valo signature is damaged (was the file transferred as text?). Convert the model again with `npx valo convert`.");
    }
    r.fail("VALO_NOT_VALO", "not a .valo file (the signature is missing).");
  }
  const std::uint32_t version = u32(bytes, 8);
  if (version != kVersion) {
    r.fail("VALO_VERSION", ".valo version " + std::to_string(version) + "; this valo reads version 1. Convert the model again with this version's `npx valo convert`.");
  }
  const std::uint64_t jsonOffset = u32(bytes, 16), jsonLength = u32(bytes, 20), binOffset = u32(bytes, 24), binLength = u32(bytes, 28);
  if (jsonOffset < kHeader || jsonOffset + jsonLength > bytes.size() || binOffset % kAlign || binOffset < jsonOffset + jsonLength || binOffset + binLength > bytes.size()) {
    r.fail("VALO_TRUNCATED", "the header's chunk sizes do not fit the file's " + std::to_string(bytes.size()) + " bytes; it is truncated or damaged.");
  }
  json doc;
  try {
    doc = json::parse(bytes.begin() + static_cast<long>(jsonOffset), bytes.begin() + static_cast<long>(jsonOffset + jsonLength));
  } catch (const std::exception& e) {
    r.fail("VALO_JSON", std::string("the scene description is not valid JSON (") + e.what() + ").");
  }
  if (!doc.is_object()) r.fail("VALO_JSON", "the scene description is not a JSON object.");
  r.bin = bytes.data() + binOffset;
  r.binLength = binLength;

  try {
    std::vector<std::shared_ptr<TextureSource>> textures;
    for (const auto& t : r.list(doc, "textures")) {
      const std::string what = "texture " + std::to_string(textures.size()) + " (" + t.value("name", "") + ")";
      auto s = std::make_shared<TextureSource>();
      s->name = t.value("name", "texture");
      s->width = static_cast<int>(r.num(t["width"], what + " width"));
      s->height = static_cast<int>(r.num(t["height"], what + " height"));
      const auto [data, length] = r.view(t["pixels"], what);
      if (s->width < 1 || s->height < 1 || length != static_cast<size_t>(s->width) * s->height * 4) {
        r.fail("VALO_RANGE", what + " has " + std::to_string(length) + " bytes of pixels; " + std::to_string(s->width) + "x" + std::to_string(s->height) + " RGBA8 needs " +
                                 std::to_string(static_cast<size_t>(s->width) * s->height * 4) + ".");
      }
      s->pixels.assign(data, data + length);
      int lw = s->width, lh = s->height;
      size_t level = 0;
      for (const auto& v : r.list(t, "mipmaps")) {
        ++level;
        lw = std::max(1, lw / 2);
        lh = std::max(1, lh / 2);
        const auto [ldata, llength] = r.view(v, what + " mip level " + std::to_string(level));
        if (llength != static_cast<size_t>(lw) * lh * 4) {
          r.fail("VALO_RANGE", what + " mip level " + std::to_string(level) + " has " + std::to_string(llength) + " bytes; " + std::to_string(lw) + "x" + std::to_string(lh) + " RGBA8 needs " +
                                   std::to_string(static_cast<size_t>(lw) * lh * 4) + ".");
        }
        s->mipLevels.emplace_back(ldata, ldata + llength);
      }
      if (lw > 1 || lh > 1) r.fail("VALO_RANGE", what + "'s mip chain stops at " + std::to_string(lw) + "x" + std::to_string(lh) + "; it must go down to 1x1.");
      s->colorSpace = t.value("colorSpace", "srgb") == "linear" ? ColorSpace::Linear : ColorSpace::Srgb;
      s->wrapS = wrap(t.value("wrapS", json()));
      s->wrapT = wrap(t.value("wrapT", json()));
      textures.push_back(std::move(s));
    }
    std::vector<std::shared_ptr<Material>> materials;
    for (const auto& m : r.list(doc, "materials")) {
      const std::string what = "material " + std::to_string(materials.size()) + " (" + m.value("name", "") + ")";
      auto mat = std::make_shared<Material>();
      mat->name = m.value("name", "material");
      mat->ambient = r.rgb(m["ambient"], what + " ambient");
      mat->diffuse = r.rgb(m["diffuse"], what + " diffuse");
      mat->specular = r.rgb(m["specular"], what + " specular");
      mat->emissive = r.rgb(m["emissive"], what + " emissive");
      mat->shininess = static_cast<float>(r.num(m["shininess"], what + " shininess"));
      mat->opacity = static_cast<float>(r.num(m["opacity"], what + " opacity"));
      mat->doubleSided = m.value("doubleSided", false);
      if (m.contains("maps") && m["maps"].is_object()) {
        for (const auto& [key, slot] : kSlots) {
          if (!m["maps"].contains(key)) continue;
          const auto ti = m["maps"][key];
          if (!ti.is_number_unsigned() || ti.get<size_t>() >= textures.size()) {
            r.fail("VALO_RANGE", what + "'s " + key + " map is texture " + ti.dump() + ", but the file has " + std::to_string(textures.size()) + ".");
          }
          mat->maps[slot] = textures[ti.get<size_t>()];
        }
      }
      materials.push_back(std::move(mat));
    }
    std::vector<std::shared_ptr<Mesh>> meshes;
    for (const auto& m : r.list(doc, "meshes")) {
      const std::string what = "mesh " + std::to_string(meshes.size()) + " (" + m.value("name", "") + ")";
      auto mesh = std::make_shared<Mesh>();
      mesh->name = m.value("name", "mesh");
      Geometry& g = mesh->geometry;
      const auto [vdata, vlength] = r.view(m["vertices"], what + " vertices");
      const auto [idata, ilength] = r.view(m["indices"], what + " indices");
      const std::string indexType = m.value("indexType", "");
      if (indexType != "uint16" && indexType != "uint32") r.fail("VALO_JSON", what + " has index type " + indexType + "; .valo has uint16 and uint32.");
      g.indexType = indexType == "uint32" ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT;
      const int indexBytes = indexType == "uint32" ? 4 : 2;
      g.indexCount = static_cast<int>(r.num(m["indexCount"], what + " indexCount"));
      if (ilength != static_cast<size_t>(g.indexCount) * indexBytes) r.fail("VALO_RANGE", what + ": " + std::to_string(g.indexCount) + " indices do not fill " + std::to_string(ilength) + " bytes.");
      g.layout.stride = static_cast<GLsizei>(r.num(m["stride"], what + " stride"));
      if (g.layout.stride <= 0 || vlength % static_cast<size_t>(g.layout.stride)) {
        r.fail("VALO_RANGE", what + ": vertex data of " + std::to_string(vlength) + " bytes is not a whole number of " + std::to_string(g.layout.stride) + "-byte vertices.");
      }
      g.vertexCount = static_cast<int>(vlength / static_cast<size_t>(g.layout.stride));
      for (const auto& a : r.list(m, "attributes")) {
        const std::string type = a.value("type", "");
        const GLenum gl = attributeType(type);
        if (!gl) r.fail("VALO_JSON", what + " attribute " + a.value("name", "") + " has unknown type " + type + ".");
        VertexAttribute attr{a.value("name", ""), a.value("size", 0), gl, a.value("normalized", false), a.value("offset", 0u)};
        attr.integer = a.value("integer", false);
        if (attr.size < 1 || attr.size > 4) r.fail("VALO_JSON", what + " attribute " + attr.name + " has size " + std::to_string(attr.size) + ".");
        g.layout.attributes.push_back(attr);
      }
      g.vertices.assign(vdata, vdata + vlength);
      g.indices.assign(idata, idata + ilength);
      for (int i = 0; i < g.indexCount; ++i) {
        std::uint32_t v;
        if (indexBytes == 4) std::memcpy(&v, &g.indices[static_cast<size_t>(i) * 4], 4);
        else {
          std::uint16_t s;
          std::memcpy(&s, &g.indices[static_cast<size_t>(i) * 2], 2);
          v = s;
        }
        if (v >= static_cast<std::uint32_t>(g.vertexCount)) r.fail("VALO_RANGE", what + ": index " + std::to_string(v) + " points past the " + std::to_string(g.vertexCount) + " vertices.");
      }
      const auto& b = m["bounds"];
      if (!b.is_object()) r.fail("VALO_JSON", what + " has no bounds.");
      g.bounds.min = r.vec3(b["min"], glm::vec3(0));
      g.bounds.max = r.vec3(b["max"], glm::vec3(0));
      for (const auto& mi : r.list(m, "materials")) {
        if (!mi.is_number_unsigned() || mi.get<size_t>() >= materials.size()) {
          r.fail("VALO_RANGE", what + " uses material " + mi.dump() + ", but the file has " + std::to_string(materials.size()) + ".");
        }
        mesh->materials.push_back(materials[mi.get<size_t>()]);
      }
      for (const auto& s : r.list(m, "submeshes")) {
        Submesh sub{s.value("start", -1), s.value("count", -1), s.value("material", -1)};
        if (sub.start < 0 || sub.count < 0 || sub.start + sub.count > g.indexCount || sub.count % 3) {
          r.fail("VALO_RANGE", mesh->name + ": submesh [" + std::to_string(sub.start) + ", +" + std::to_string(sub.count) + ") is not a whole range of triangles in " + std::to_string(g.indexCount) + " indices.");
        }
        if (sub.materialIndex < 0 || sub.materialIndex >= static_cast<int>(mesh->materials.size())) {
          r.fail("VALO_RANGE", mesh->name + ": submesh uses material " + std::to_string(sub.materialIndex) + ", but the mesh has " + std::to_string(mesh->materials.size()) + ".");
        }
        mesh->submeshes.push_back(sub);
      }
      meshes.push_back(std::move(mesh));
    }
    std::vector<Light> lights;
    for (const auto& l : r.list(doc, "lights")) {
      Light light;
      const std::string kind = l.value("kind", "");
      if (kind == "ambient") light.kind = LightKind::Ambient;
      else if (kind == "directional") light.kind = LightKind::Directional;
      else if (kind == "point") light.kind = LightKind::Point;
      else if (kind == "spot") light.kind = LightKind::Spot;
      else r.fail("VALO_JSON", "a light has unknown kind " + kind + ".");
      light.color = r.drgb(l["color"], "light colour");
      light.intensity = r.num(l["intensity"], "light intensity");
      light.direction = r.vec3(l.value("direction", json()), light.direction);
      light.attenuation = r.vec3(l.value("attenuation", json()), light.attenuation);
      light.innerAngle = static_cast<float>(l.value("innerAngle", 20.0));
      light.outerAngle = static_cast<float>(l.value("outerAngle", 30.0));
      lights.push_back(light);
    }
    std::vector<CameraInfo> cameras;
    for (const auto& c : r.list(doc, "cameras")) {
      CameraInfo info;
      info.projection = c.value("projection", "perspective") == "orthographic" ? Projection::Orthographic : Projection::Perspective;
      info.fov = static_cast<float>(c.value("fov", 45.0));
      info.near = static_cast<float>(c.value("near", 0.1));
      info.far = static_cast<float>(c.value("far", 1000.0));
      info.orthoHeight = static_cast<float>(c.value("orthoHeight", 10.0));
      cameras.push_back(info);
    }

    auto scene = std::make_unique<Scene>();
    std::vector<Node*> nodes;
    const auto& list = r.list(doc, "nodes");
    if (list.empty()) r.fail("VALO_JSON", "the file has no nodes.");
    for (const auto& n : list) {
      const size_t i = nodes.size();
      const std::string name = n.value("name", "");
      const std::string what = "node " + std::to_string(i) + " (" + name + ")";
      std::unique_ptr<Node> owned;
      Node* node = scene.get();
      if (i > 0) {
        owned = std::make_unique<Node>(name);
        node = owned.get();
      } else {
        if (n.value("parent", 0) != -1) r.fail("VALO_JSON", "the first node must be the root (parent -1).");
        node->name = name;
      }
      const auto& mtx = n["matrix"];
      if (!mtx.is_array() || mtx.size() != 16) r.fail("VALO_JSON", what + " has no 16-number matrix.");
      glm::mat4 m;
      for (int k = 0; k < 16; ++k) m[k / 4][k % 4] = static_cast<float>(r.num(mtx[static_cast<size_t>(k)], what + " matrix"));
      node->matrix = m;
      node->visible = n.value("visible", true);
      if (n.contains("mesh")) {
        const auto& mi = n["mesh"];
        if (!mi.is_number_unsigned() || mi.get<size_t>() >= meshes.size()) r.fail("VALO_RANGE", what + " uses mesh " + mi.dump() + ", but the file has " + std::to_string(meshes.size()) + ".");
        node->mesh = meshes[mi.get<size_t>()];
      }
      if (n.contains("light")) {
        const auto& li = n["light"];
        if (!li.is_number_unsigned() || li.get<size_t>() >= lights.size()) r.fail("VALO_RANGE", what + " uses light " + li.dump() + ", but the file has " + std::to_string(lights.size()) + ".");
        node->light = lights[li.get<size_t>()];
      }
      if (n.contains("camera")) {
        const auto& ci = n["camera"];
        if (!ci.is_number_unsigned() || ci.get<size_t>() >= cameras.size()) r.fail("VALO_RANGE", what + " uses camera " + ci.dump() + ", but the file has " + std::to_string(cameras.size()) + ".");
        node->camera = cameras[ci.get<size_t>()];
      }
      if (i > 0) {
        const int parent = n.value("parent", -2);
        if (parent < 0 || static_cast<size_t>(parent) >= nodes.size()) r.fail("VALO_RANGE", what + " has parent " + std::to_string(parent) + "; parents must come first.");
        node = &nodes[static_cast<size_t>(parent)]->add(std::move(owned));
      }
      nodes.push_back(node);
    }
    scene->updateWorldMatrix();
    return scene;
  } catch (const json::exception& e) {
    r.fail("VALO_JSON", std::string("the scene description is incomplete (") + e.what() + ").");
  }
}

std::unique_ptr<Scene> readValoFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ValoError("FILE_READ", path + ": cannot open the file.");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto slash = path.find_last_of("/\\");
  return readValo(bytes, slash == std::string::npos ? path : path.substr(slash + 1));
}

}  // namespace valo
