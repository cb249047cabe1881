// Checks the rules of native/FORMAT.md ("What a reader checks") in their order, as
// src/format/valo-file.ts does, so that both readers give a damaged file the same code.
// Every JSON value is looked up with find() and type-checked before use, and every number
// is read as a double and compared in double, as JavaScript compares it.
#include "format/valo_file.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "errors.h"
#include "scene/clip.h"
#include "scene/deform.h"

namespace valo {

namespace {

using json = nlohmann::json;
constexpr std::uint8_t kMagic[8] = {0x56, 0x41, 0x4c, 0x4f, 0x00, 0x0d, 0x0a, 0x1a};
constexpr std::uint32_t kVersion = 2;  // and version 1, which has no skins, blend shapes, rigs or clips
constexpr double kCurveKeyBytes = 29;  // time f64, value and four tangent steps f32, interpolation u8
constexpr std::uint32_t kHeader = 32;
constexpr double kAlign = 16;
constexpr double kMaxJsonBytes = 64.0 * 1024 * 1024;
constexpr double kMaxListLength = 1048576;
constexpr double kMaxSide = 16384;
constexpr double kMaxStride = 255;  // WebGL's limit
constexpr std::size_t kMaxAttributes = 16;
constexpr int kMaxDepth = 1024;

const char* const kJson = "VALO_JSON";
const char* const kRange = "VALO_RANGE";
const char* const kLimit = "VALO_LIMIT";

std::uint32_t u32(const std::vector<std::uint8_t>& b, size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 | static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

/** Number.isInteger. */
bool isInteger(double x) { return std::isfinite(x) && std::trunc(x) == x; }

/** A number for a message, as JavaScript would print it (shortest text that reads back). */
std::string text(double x) {
  char b[40];
  if (isInteger(x) && std::fabs(x) < 1e21) {
    std::snprintf(b, sizeof b, "%.0f", x == 0 ? 0.0 : x);
    return b;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(b, sizeof b, "%.*g", precision, x);
    if (std::strtod(b, nullptr) == x) break;
  }
  return b;
}

/** Math.fround: doubles past the float range become infinities rather than undefined behaviour. */
float toFloat(double x) {
  constexpr double kOverflow = 0x1.ffffffp127;  // halfway between FLT_MAX and 2^128 rounds up
  if (x >= kOverflow) return std::numeric_limits<float>::infinity();
  if (x <= -kOverflow) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(x);
}

/** A file's name for an item in a message: at most 60 bytes, cut on a UTF-8 character boundary. */
std::string shortName(const std::string& name) {
  if (name.size() <= 60) return name;
  size_t end = 60;
  while (end > 0 && (static_cast<unsigned char>(name[end]) & 0xc0) == 0x80) --end;
  return name.substr(0, end) + "…";
}

const char* typeName(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "a list";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "not a JSON value";
  }
}

struct AttributeType {
  const char* name;
  GLenum gl;
  double bytes;
  bool integer;
};
const AttributeType kAttributeTypes[] = {{"float", GL_FLOAT, 4, false}, {"half", GL_HALF_FLOAT, 2, false},      {"byte", GL_BYTE, 1, true}, {"ubyte", GL_UNSIGNED_BYTE, 1, true},
                                         {"short", GL_SHORT, 2, true},  {"ushort", GL_UNSIGNED_SHORT, 2, true}, {"int", GL_INT, 4, true},   {"uint", GL_UNSIGNED_INT, 4, true}};

const std::pair<const char*, MapSlot> kSlots[] = {{"diffuse", MapSlot::Diffuse}, {"normal", MapSlot::Normal}, {"bump", MapSlot::Bump},
                                                  {"specular", MapSlot::Specular}, {"emissive", MapSlot::Emissive}, {"opacity", MapSlot::Opacity}};

/** A byte range of the binary chunk, checked (integers, aligned, inside). */
struct View {
  double offset;
  double length;
  bool operator==(const View& o) const { return offset == o.offset && length == o.length; }
};

/** An attribute as the file gives it, for rule 6.10's comparison; absent flags are false. */
struct AttributeSpec {
  std::string name;
  double size;
  size_t type;
  double offset;
  bool normalized;
  bool integer;
  bool operator==(const AttributeSpec& o) const {
    return name == o.name && size == o.size && type == o.type && offset == o.offset && normalized == o.normalized && integer == o.integer;
  }
};

/** What rule 6.10 compares between meshes that name the same vertex and index bytes. */
struct GeometrySpec {
  size_t mesh;
  std::string what;
  double stride;
  double vertexCount;
  std::vector<AttributeSpec> attributes;
  bool uint32;
  double indexCount;
  std::array<double, 6> bounds;
  std::shared_ptr<Geometry> geometry;
};

struct Reader {
  const std::string& file;
  const std::uint8_t* bin = nullptr;
  double binLength = 0;
  /** Bytes copied out of the file so far (the copy budget). */
  double copied = 0;

  [[noreturn]] void fail(const char* code, const std::string& why) const { throw ValoError(code, file + ": " + why); }

  // Lookups. `o` is an object whenever these are called: entries are checked first.
  static const json* member(const json& o, const char* key) {
    const auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
  }
  const json& present(const json& o, const char* key, const std::string& what, const char* expected) const {
    const json* v = member(o, key);
    if (!v) fail(kJson, what + " has no \"" + key + "\" (" + expected + ").");
    return *v;
  }
  [[noreturn]] void wrongType(const json& v, const std::string& what, const char* expected) const { fail(kJson, what + " is " + typeName(v) + ", not " + expected + "."); }

  const json& entry(const json& v, const std::string& what) const {
    if (!v.is_object()) wrongType(v, what, "an object");
    return v;
  }
  double numberValue(const json& v, const std::string& what) const {
    if (!v.is_number()) wrongType(v, what, "a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(kJson, what + " is not a finite number.");
    return x;
  }
  double number(const json& o, const char* key, const std::string& what) const { return numberValue(present(o, key, what, "a number"), what + " " + key); }
  const std::string& string(const json& o, const char* key, const std::string& what) const {
    const json& v = present(o, key, what, "a string");
    if (!v.is_string()) wrongType(v, what + " " + key, "a string");
    return v.get_ref<const std::string&>();
  }
  bool boolean(const json& o, const char* key, const std::string& what) const {
    const json& v = present(o, key, what, "true or false");
    if (!v.is_boolean()) wrongType(v, what + " " + key, "true or false");
    return v.get<bool>();
  }
  /** Absent is false; present must be a boolean. */
  bool optionalBoolean(const json& o, const char* key, const std::string& what, bool absent = false) const {
    const json* v = member(o, key);
    if (!v) return absent;
    if (!v->is_boolean()) wrongType(*v, what + " " + key, "true or false");
    return v->get<bool>();
  }
  const json::array_t& list(const json& o, const char* key, const std::string& what) const {
    const json& v = present(o, key, what, "a list");
    if (!v.is_array()) wrongType(v, what + " " + key, "a list");
    return v.get_ref<const json::array_t&>();
  }
  const json& object(const json& o, const char* key, const std::string& what) const {
    const json& v = present(o, key, what, "an object");
    if (!v.is_object()) wrongType(v, what + " " + key, "an object");
    return v;
  }
  /** The position of the value in `names`. */
  size_t oneOf(const json& o, const char* key, std::initializer_list<const char*> names, const std::string& what) const {
    std::string expected;
    for (const char* n : names) expected += std::string(expected.empty() ? "" : ", ") + n;
    expected = "one of " + expected;
    const json& v = present(o, key, what, expected.c_str());
    if (v.is_string()) {
      size_t i = 0;
      for (const char* n : names) {
        if (v.get_ref<const std::string&>() == n) return i;
        ++i;
      }
      fail(kJson, what + " " + key + " is \"" + shortName(v.get_ref<const std::string&>()) + "\", not " + expected + ".");
    }
    wrongType(v, what + " " + key, expected.c_str());
  }
  /** RGB and vec3: a list of exactly 3 numbers. */
  glm::dvec3 triple(const json& o, const char* key, const std::string& what, const char* kind) const {
    const json& v = present(o, key, what, kind);
    const std::string name = what + " " + key;
    if (!v.is_array()) wrongType(v, name, kind);
    const auto& a = v.get_ref<const json::array_t&>();
    if (a.size() != 3) fail(kJson, name + " has " + std::to_string(a.size()) + " entries, not 3 (" + kind + ").");
    return {numberValue(a[0], name + "[0]"), numberValue(a[1], name + "[1]"), numberValue(a[2], name + "[2]")};
  }
  /** An index into `owner`'s list of `length` `items`: a number (else JSON), an integer in range (else RANGE). */
  size_t index(const json& v, size_t length, const std::string& what, const char* owner, const std::string& items) const {
    const double i = numberValue(v, what);
    if (!isInteger(i) || i < 0 || i >= static_cast<double>(length)) {
      fail(kRange, what + " is " + text(i) + ", but " + owner + " has " + std::to_string(length) + " " + (length == 1 ? items.substr(0, items.size() - 1) : items) + ".");
    }
    return static_cast<size_t>(i);
  }
  View viewValue(const json& v, const std::string& what) const {
    if (!v.is_object()) wrongType(v, what, "a view ({ \"offset\", \"length\" })");
    const double offset = number(v, "offset", what), length = number(v, "length", what);
    if (!isInteger(offset) || !isInteger(length) || offset < 0 || length < 0) fail(kRange, what + " has offset " + text(offset) + " and length " + text(length) + "; both must be whole numbers of at least 0.");
    if (std::fmod(offset, kAlign) != 0) fail(kRange, what + " starts at " + text(offset) + ", which is not a multiple of 16.");
    if (offset + length > binLength) fail(kRange, what + " (bytes " + text(offset) + " to " + text(offset + length) + ") points outside the binary chunk's " + text(binLength) + " bytes.");
    return {offset, length};
  }
  View view(const json& o, const char* key, const std::string& what) const { return viewValue(present(o, key, what, "a view"), what + " " + key); }
  /** The copy budget: what the reader copies out of the file may not exceed the binary chunk. */
  void take(double bytes, const std::string& what) {
    copied += bytes;
    if (copied > binLength) {
      fail(kLimit, what + " would bring the bytes copied out of the file to " + text(copied) + ", more than its binary chunk's " + text(binLength) +
                       " (the file names the same bytes many times over).");
    }
  }
  std::vector<std::uint8_t> copy(const View& v) const {
    const auto* start = bin + static_cast<size_t>(v.offset);
    return {start, start + static_cast<size_t>(v.length)};
  }
};

/** Rule 1: the header; returns the JSON chunk and the binary chunk as offset and length. */
std::array<std::uint64_t, 4> checkHeader(const Reader& r, const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < kHeader || !isValoFile(bytes)) {
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), kMagic, 4) == 0) {
      r.fail("VALO_DAMAGED", "the .valo signature is damaged (was the file transferred as text?). Convert the model again with `npx valo convert`.");
    }
    r.fail("VALO_NOT_VALO", "not a .valo file (the signature is missing).");
  }
  const std::uint32_t version = u32(bytes, 8);
  if (version != 1 && version != kVersion) {
    r.fail("VALO_VERSION", ".valo version " + std::to_string(version) + "; this valo reads versions 1 and 2. Convert the model again with this version's `npx valo convert`.");
  }
  // u32 sums fit a uint64 (and a double) exactly.
  const std::uint64_t jsonOffset = u32(bytes, 16), jsonLength = u32(bytes, 20), binOffset = u32(bytes, 24), binLength = u32(bytes, 28);
  if (jsonOffset < kHeader || jsonOffset + jsonLength > bytes.size() || binOffset % 16 || binOffset < jsonOffset + jsonLength || binOffset + binLength > bytes.size()) {
    r.fail("VALO_TRUNCATED", "the header's chunk sizes do not fit the file's " + std::to_string(bytes.size()) + " bytes; it is truncated or damaged.");
  }
  if (static_cast<double>(jsonLength) > kMaxJsonBytes) {
    r.fail(kLimit, "the scene description is " + std::to_string(jsonLength) + " bytes of JSON; readers take at most 64 MiB.");
  }
  return {jsonOffset, jsonLength, binOffset, binLength};
}

/** Rule 2: UTF-8 JSON (an optional BOM), whitespace around one object, nothing else. */
json parseDescription(const Reader& r, const std::uint8_t* start, size_t length) {
  // nlohmann's lexer takes a NUL byte for the end of the input and ignores what follows;
  // JSON text cannot hold one (not even in a string), so any NUL is an error here.
  if (const void* nul = std::memchr(start, 0, length)) {
    r.fail(kJson, "the scene description is not valid JSON (a NUL byte at byte " + std::to_string(static_cast<const std::uint8_t*>(nul) - start) + " of the JSON chunk).");
  }
  json doc;
  try {
    // Strict: trailing non-whitespace, invalid UTF-8, lone surrogate escapes and numbers past
    // the double range (1e400) all throw; a leading UTF-8 BOM is skipped.
    doc = json::parse(start, start + length);
  } catch (const json::exception& e) {
    std::string why = e.what();
    if (why.size() > 200) why = shortName(why.substr(0, 200));
    r.fail(kJson, "the scene description is not valid JSON (" + why + ").");
  }
  if (!doc.is_object()) r.fail(kJson, std::string("the scene description is ") + typeName(doc) + ", not a JSON object.");
  return doc;
}

}  // namespace

bool isValoFile(const std::vector<std::uint8_t>& b) { return b.size() >= 8 && std::memcmp(b.data(), kMagic, 8) == 0; }

std::unique_ptr<Scene> readValo(const std::vector<std::uint8_t>& bytes, const std::string& file) {
  Reader r{file};
  const auto [jsonOffset, jsonLength, binOffset, binLength] = checkHeader(r, bytes);
  const json doc = parseDescription(r, bytes.data() + jsonOffset, static_cast<size_t>(jsonLength));
  r.bin = bytes.data() + binOffset;
  r.binLength = static_cast<double>(binLength);

  // 3. The lists, each present, a list and not too long.
  std::map<std::string, const json::array_t*> lists;
  for (const char* key : {"textures", "materials", "meshes", "lights", "cameras", "nodes"}) {
    const json* v = Reader::member(doc, key);
    if (!v) r.fail(kJson, std::string("the scene description has no \"") + key + "\" list.");
    if (!v->is_array()) r.wrongType(*v, std::string("the scene description's \"") + key + "\"", "a list");
    const auto& l = v->get_ref<const json::array_t&>();
    if (static_cast<double>(l.size()) > kMaxListLength) r.fail(kLimit, std::string("the file has ") + std::to_string(l.size()) + " " + key + "; readers take at most 1048576.");
    lists[key] = &l;
  }
  if (lists["nodes"]->empty()) r.fail(kJson, "the file has no nodes (node 0 is the root).");
  static const json::array_t kNoClips;
  const json::array_t* clipList = &kNoClips;
  if (const json* v = Reader::member(doc, "clips")) {
    if (!v->is_array()) r.wrongType(*v, "the scene description's \"clips\"", "a list");
    clipList = &v->get_ref<const json::array_t&>();
    if (static_cast<double>(clipList->size()) > kMaxListLength) r.fail(kLimit, "the file has " + std::to_string(clipList->size()) + " clips; readers take at most 1048576.");
  }

  // 4. Textures.
  std::vector<std::shared_ptr<TextureSource>> textures;
  for (const json& entry : *lists["textures"]) {
    std::string what = "texture " + std::to_string(textures.size());
    const json& t = r.entry(entry, what);
    const std::string& name = r.string(t, "name", what);
    what += " (" + shortName(name) + ")";
    double side[2];
    for (int k = 0; k < 2; ++k) {
      const char* key = k == 0 ? "width" : "height";
      const double s = r.number(t, key, what);
      if (!isInteger(s) || s < 1) r.fail(kRange, what + " " + key + " is " + text(s) + "; it must be a whole number of at least 1.");
      if (s > kMaxSide) r.fail(kLimit, what + " " + key + " is " + text(s) + "; readers take at most 16384.");
      side[k] = s;
    }
    const double w = side[0], h = side[1];
    const View pixels = r.view(t, "pixels", what);
    if (pixels.length != w * h * 4) r.fail(kRange, what + " has " + text(pixels.length) + " bytes of pixels; " + text(w) + "x" + text(h) + " RGBA8 needs " + text(w * h * 4) + ".");
    const auto& mipmaps = r.list(t, "mipmaps", what);
    size_t levels = 0;
    for (double s = std::max(w, h); s >= 2; s = std::floor(s / 2)) ++levels;  // floor(log2(max(w, h)))
    if (mipmaps.size() != levels) {
      r.fail(kRange, what + " has " + std::to_string(mipmaps.size()) + " mip levels; " + text(w) + "x" + text(h) + " needs " + std::to_string(levels) + ", down to 1x1.");
    }
    std::vector<View> levelViews;
    double levelBytes = 0;
    for (size_t k = 1; k <= levels; ++k) {
      const std::string level = what + " mip level " + std::to_string(k);
      const View v = r.viewValue(mipmaps[k - 1], level);
      const double lw = std::max(1.0, std::floor(std::ldexp(w, -static_cast<int>(k)))), lh = std::max(1.0, std::floor(std::ldexp(h, -static_cast<int>(k))));
      if (v.length != lw * lh * 4) r.fail(kRange, level + " has " + text(v.length) + " bytes; " + text(lw) + "x" + text(lh) + " RGBA8 needs " + text(lw * lh * 4) + ".");
      levelViews.push_back(v);
      levelBytes += v.length;
    }
    auto s = std::make_shared<TextureSource>();
    s->colorSpace = r.oneOf(t, "colorSpace", {"srgb", "linear"}, what) == 1 ? ColorSpace::Linear : ColorSpace::Srgb;
    const Wrap wraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror};
    s->wrapS = wraps[r.oneOf(t, "wrapS", {"repeat", "clamp", "mirror"}, what)];
    s->wrapT = wraps[r.oneOf(t, "wrapT", {"repeat", "clamp", "mirror"}, what)];
    r.take(pixels.length + levelBytes, what);
    s->name = name;
    s->width = static_cast<int>(w);
    s->height = static_cast<int>(h);
    s->pixels = r.copy(pixels);
    for (const View& v : levelViews) s->mipLevels.push_back(r.copy(v));
    textures.push_back(std::move(s));
  }

  // 5. Materials.
  std::vector<std::shared_ptr<Material>> materials;
  for (const json& entry : *lists["materials"]) {
    std::string what = "material " + std::to_string(materials.size());
    const json& m = r.entry(entry, what);
    auto mat = std::make_shared<Material>();
    mat->name = r.string(m, "name", what);
    what += " (" + shortName(mat->name) + ")";
    glm::vec3* colours[] = {&mat->ambient, &mat->diffuse, &mat->specular, &mat->emissive};
    int c = 0;
    for (const char* key : {"ambient", "diffuse", "specular", "emissive"}) {
      const glm::dvec3 v = r.triple(m, key, what, "an RGB triple");
      *colours[c++] = {toFloat(v.x), toFloat(v.y), toFloat(v.z)};
    }
    mat->shininess = toFloat(r.number(m, "shininess", what));
    mat->opacity = toFloat(r.number(m, "opacity", what));
    mat->doubleSided = r.boolean(m, "doubleSided", what);
    mat->shadowCatcher = r.optionalBoolean(m, "shadowCatcher", what);
    const json& maps = r.object(m, "maps", what);
    for (const auto& [key, slot] : kSlots) {
      const json* ti = Reader::member(maps, key);
      if (!ti) continue;
      mat->maps[slot] = textures[r.index(*ti, textures.size(), what + " " + key + " map", "the file", "textures")];
    }
    materials.push_back(std::move(mat));
  }

  // 6. Meshes.
  std::vector<std::shared_ptr<Mesh>> meshes;
  std::map<std::array<double, 4>, GeometrySpec> geometries;  // by vertex and index view
  struct PendingSkin {
    Mesh* mesh;
    const json::array_t* bones;
    std::string what;
  };
  std::vector<PendingSkin> pendingSkins;
  double deformed = 0;  // the deform budget
  for (const json& entry : *lists["meshes"]) {
    std::string what = "mesh " + std::to_string(meshes.size());
    const json& m = r.entry(entry, what);
    auto mesh = std::make_shared<Mesh>();
    mesh->name = r.string(m, "name", what);
    what += " (" + shortName(mesh->name) + ")";
    GeometrySpec spec;
    spec.mesh = meshes.size();
    spec.what = what;
    const View vertices = r.view(m, "vertices", what);
    spec.stride = r.number(m, "stride", what);
    if (!isInteger(spec.stride) || spec.stride < 1 || spec.stride > kMaxStride) r.fail(kRange, what + " stride is " + text(spec.stride) + "; it must be a whole number from 1 to 255.");
    spec.vertexCount = r.number(m, "vertexCount", what);
    if (!isInteger(spec.vertexCount) || spec.vertexCount < 0) r.fail(kRange, what + " vertexCount is " + text(spec.vertexCount) + "; it must be a whole number of at least 0.");
    if (spec.vertexCount * spec.stride != vertices.length) {
      r.fail(kRange, what + ": " + text(spec.vertexCount) + " vertices of " + text(spec.stride) + " bytes do not fill its " + text(vertices.length) + " bytes of vertices.");
    }

    const auto& attributes = r.list(m, "attributes", what);
    if (attributes.size() > kMaxAttributes) r.fail(kLimit, what + " has " + std::to_string(attributes.size()) + " attributes; readers take at most 16.");
    for (size_t k = 0; k < attributes.size(); ++k) {
      std::string at = what + " attribute " + std::to_string(k);
      const json& a = r.entry(attributes[k], at);
      AttributeSpec as;
      as.name = r.string(a, "name", at);
      at += " (" + shortName(as.name) + ")";
      as.size = r.number(a, "size", at);
      as.type = r.oneOf(a, "type", {"float", "half", "byte", "ubyte", "short", "ushort", "int", "uint"}, at);
      as.offset = r.number(a, "offset", at);
      as.normalized = r.optionalBoolean(a, "normalized", at);
      as.integer = r.optionalBoolean(a, "integer", at);
      const AttributeType& type = kAttributeTypes[as.type];
      if (!isInteger(as.size) || as.size < 1 || as.size > 4) r.fail(kRange, at + " size is " + text(as.size) + "; it must be 1, 2, 3 or 4.");
      if (!isInteger(as.offset) || as.offset < 0 || std::fmod(as.offset, type.bytes) != 0) {
        r.fail(kRange, at + " offset is " + text(as.offset) + "; it must be a whole number of at least 0 and a multiple of " + type.name + "'s " + text(type.bytes) + " bytes.");
      }
      if (std::fmod(spec.stride, type.bytes) != 0) r.fail(kRange, at + ": the stride " + text(spec.stride) + " is not a multiple of " + type.name + "'s " + text(type.bytes) + " bytes.");
      if (as.offset + as.size * type.bytes > spec.stride) {
        r.fail(kRange, at + " (bytes " + text(as.offset) + " to " + text(as.offset + as.size * type.bytes) + ") runs past the " + text(spec.stride) + "-byte vertex.");
      }
      if (as.integer && !type.integer) r.fail(kRange, at + " is read as an integer, but its type " + type.name + " is not an integer type.");
      spec.attributes.push_back(std::move(as));
    }

    spec.uint32 = r.oneOf(m, "indexType", {"uint16", "uint32"}, what) == 1;
    spec.indexCount = r.number(m, "indexCount", what);
    if (!isInteger(spec.indexCount) || spec.indexCount < 0) r.fail(kRange, what + " indexCount is " + text(spec.indexCount) + "; it must be a whole number of at least 0.");
    const View indices = r.view(m, "indices", what);
    const double indexBytes = spec.uint32 ? 4 : 2;
    if (indices.length != spec.indexCount * indexBytes) {
      r.fail(kRange, what + ": " + text(spec.indexCount) + (spec.uint32 ? " uint32" : " uint16") + " indices need " + text(spec.indexCount * indexBytes) + " bytes, but its index view has " +
                         text(indices.length) + ".");
    }

    const json& bounds = r.object(m, "bounds", what);
    const glm::dvec3 min = r.triple(bounds, "min", what + " bounds", "a vec3"), max = r.triple(bounds, "max", what + " bounds", "a vec3");
    spec.bounds = {min.x, min.y, min.z, max.x, max.y, max.z};

    const auto& meshMaterials = r.list(m, "materials", what);
    for (size_t k = 0; k < meshMaterials.size(); ++k) {
      const size_t i = r.index(meshMaterials[k], materials.size(), what + " material " + std::to_string(k), "the file", "materials");
      mesh->materials.push_back(materials[i]);
    }

    const auto& submeshes = r.list(m, "submeshes", what);
    for (size_t k = 0; k < submeshes.size(); ++k) {
      const std::string at = what + " submesh " + std::to_string(k);
      const json& s = r.entry(submeshes[k], at);
      const double start = r.number(s, "start", at), count = r.number(s, "count", at), material = r.number(s, "material", at);
      if (!isInteger(start) || !isInteger(count) || start < 0 || count < 0 || std::fmod(count, 3) != 0 || start + count > spec.indexCount) {
        r.fail(kRange, at + " [" + text(start) + ", +" + text(count) + ") is not a whole range of triangles in the " + text(spec.indexCount) + " indices.");
      }
      if (!isInteger(material) || material < 0 || material >= static_cast<double>(mesh->materials.size())) {
        r.fail(kRange, at + " uses material " + text(material) + ", but the mesh has " + std::to_string(mesh->materials.size()) + ".");
      }
      mesh->submeshes.push_back({static_cast<std::int64_t>(start), static_cast<std::int64_t>(count), static_cast<int>(material)});
    }

    // 10. The same vertex and index bytes as an earlier mesh: the same geometry, one copy.
    const std::array<double, 4> key{vertices.offset, vertices.length, indices.offset, indices.length};
    if (const auto it = geometries.find(key); it != geometries.end()) {
      const GeometrySpec& first = it->second;
      const char* differs = first.stride != spec.stride                 ? "stride"
                            : first.vertexCount != spec.vertexCount     ? "vertexCount"
                            : !(first.attributes == spec.attributes)    ? "attributes"
                            : first.uint32 != spec.uint32               ? "indexType"
                            : first.indexCount != spec.indexCount       ? "indexCount"
                            : first.bounds != spec.bounds               ? "bounds"
                                                                        : nullptr;
      if (differs) r.fail(kRange, what + " names the vertices and indices of " + first.what + " but has other " + differs + "; meshes that share bytes share their geometry.");
      mesh->geometry = first.geometry;
    } else {
      r.take(vertices.length + indices.length, what);
      const std::uint8_t* ib = r.bin + static_cast<size_t>(indices.offset);
      const auto count = static_cast<size_t>(spec.indexCount);
      for (size_t i = 0; i < count; ++i) {
        std::uint32_t v;
        if (spec.uint32) std::memcpy(&v, ib + i * 4, 4);
        else {
          std::uint16_t s;
          std::memcpy(&s, ib + i * 2, 2);
          v = s;
        }
        if (static_cast<double>(v) >= spec.vertexCount) r.fail(kRange, what + ": index " + std::to_string(i) + " is " + std::to_string(v) + ", past its " + text(spec.vertexCount) + " vertices.");
      }
      Geometry& g = *mesh->geometry;
      g.vertices = r.copy(vertices);
      g.indices = r.copy(indices);
      g.layout.stride = static_cast<GLsizei>(spec.stride);
      for (const AttributeSpec& a : spec.attributes) {
        VertexAttribute attr{a.name, static_cast<GLint>(a.size), kAttributeTypes[a.type].gl, a.normalized, static_cast<GLuint>(a.offset)};
        attr.integer = a.integer;
        g.layout.attributes.push_back(std::move(attr));
      }
      g.indexType = spec.uint32 ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT;
      g.indexCount = static_cast<std::int64_t>(spec.indexCount);
      g.vertexCount = static_cast<std::int64_t>(spec.vertexCount);
      g.bounds.min = {toFloat(min.x), toFloat(min.y), toFloat(min.z)};
      g.bounds.max = {toFloat(max.x), toFloat(max.y), toFloat(max.z)};
      spec.geometry = mesh->geometry;
      geometries.emplace(key, std::move(spec));
    }

    // 11. Blend shapes.
    if (const json* v = Reader::member(m, "morphs")) {
      if (!v->is_array()) r.wrongType(*v, what + " morphs", "a list");
      const auto& list = v->get_ref<const json::array_t&>();
      if (static_cast<double>(list.size()) > kMaxListLength) r.fail(kLimit, what + " has " + std::to_string(list.size()) + " blend shapes; readers take at most 1048576.");
      for (size_t k = 0; k < list.size(); ++k) {
        std::string at = what + " blend shape " + std::to_string(k);
        const json& t = r.entry(list[k], at);
        MorphTarget target;
        target.name = r.string(t, "name", at);
        at += " (" + shortName(target.name) + ")";
        const View positions = r.view(t, "positions", at);
        const double vertexCount = static_cast<double>(mesh->geometry->vertexCount);
        if (positions.length != vertexCount * 12) r.fail(kRange, at + " has " + text(positions.length) + " bytes of positions; " + text(vertexCount) + " vertices need " + text(vertexCount * 12) + ".");
        target.relative = r.boolean(t, "relative", at);
        target.weight = r.number(t, "weight", at);
        std::optional<View> normals;
        if (Reader::member(t, "normals")) {
          normals = r.view(t, "normals", at);
          if (normals->length != vertexCount * 12) r.fail(kRange, at + " has " + text(normals->length) + " bytes of normals; " + text(vertexCount) + " vertices need " + text(vertexCount * 12) + ".");
        }
        r.take(positions.length + (normals ? normals->length : 0), at);
        target.position.resize(static_cast<size_t>(positions.length / 4));
        std::memcpy(target.position.data(), r.bin + static_cast<size_t>(positions.offset), static_cast<size_t>(positions.length));
        if (normals) {
          target.normal.resize(static_cast<size_t>(normals->length / 4));
          std::memcpy(target.normal.data(), r.bin + static_cast<size_t>(normals->offset), static_cast<size_t>(normals->length));
        }
        mesh->morphTargets.push_back(std::move(target));
      }
    }
    // 12. The skin; its bones are checked with the nodes (rule 10).
    if (const json* v = Reader::member(m, "skin")) {
      const std::string at = what + " skin";
      const json& k = r.entry(*v, at);
      const auto& bones = r.list(k, "bones", at);
      if (static_cast<double>(bones.size()) > kMaxListLength) r.fail(kLimit, at + " has " + std::to_string(bones.size()) + " bones; readers take at most 1048576.");
      const View bind = r.view(k, "bindTransforms", at);
      const double want = static_cast<double>(bones.size()) * 64;
      if (bind.length != want) r.fail(kRange, at + " has " + text(bind.length) + " bytes of bind transforms; " + std::to_string(bones.size()) + " bones need " + text(want) + ".");
      Skin skin;
      skin.method = r.oneOf(k, "method", {"linear", "dual-quaternion"}, at) == 1 ? SkinningMethod::DualQuaternion : SkinningMethod::Linear;
      auto has = [&](const char* name, GLenum type) {
        const VertexAttribute* a = mesh->geometry->attribute(name);
        return a && a->type == type && a->size == 4;
      };
      if (!has("aSkinIndex", GL_UNSIGNED_SHORT) || !has("aSkinWeight", GL_FLOAT)) r.fail(kRange, what + " has a skin but no aSkinIndex (4 x ushort) and aSkinWeight (4 x float) attributes.");
      r.take(bind.length, at);
      skin.bindTransforms.resize(static_cast<size_t>(bind.length / 4));
      if (bind.length > 0) std::memcpy(skin.bindTransforms.data(), r.bin + static_cast<size_t>(bind.offset), static_cast<size_t>(bind.length));
      mesh->skin = std::move(skin);
      pendingSkins.push_back({mesh.get(), &bones, what});
    }
    if (mesh->skin || !mesh->morphTargets.empty()) {
      // 13. Drawn from its own copy, posed; the shared geometry stays the undeformed base.
      deformed += vertices.length;
      if (deformed > r.binLength) r.fail(kLimit, what + ": the vertices of its skinned and blend-shaped meshes, each copied to deform, come to more than the " + text(r.binLength) + "-byte binary chunk.");
      mesh->base = mesh->geometry;
      mesh->geometry = std::make_shared<Geometry>(*mesh->base);
    }
    meshes.push_back(std::move(mesh));
  }

  // 7. Lights.
  std::vector<Light> lights;
  for (const json& entry : *lists["lights"]) {
    const std::string what = "light " + std::to_string(lights.size());
    const json& l = r.entry(entry, what);
    Light light;
    const LightKind kinds[] = {LightKind::Ambient, LightKind::Directional, LightKind::Point, LightKind::Spot};
    light.kind = kinds[r.oneOf(l, "kind", {"ambient", "directional", "point", "spot"}, what)];
    light.color = r.triple(l, "color", what, "an RGB triple");
    light.intensity = r.number(l, "intensity", what);
    auto vec3 = [&](const char* key) {
      const glm::dvec3 v = r.triple(l, key, what, "a vec3");
      return glm::vec3(toFloat(v.x), toFloat(v.y), toFloat(v.z));
    };
    if (light.kind == LightKind::Directional || light.kind == LightKind::Spot) light.direction = vec3("direction");
    if (light.kind == LightKind::Point || light.kind == LightKind::Spot) light.attenuation = vec3("attenuation");
    if (light.kind == LightKind::Spot) {
      light.innerAngle = toFloat(r.number(l, "innerAngle", what));
      light.outerAngle = toFloat(r.number(l, "outerAngle", what));
    }
    if (light.kind == LightKind::Directional || light.kind == LightKind::Spot) light.castShadow = r.optionalBoolean(l, "castShadow", what);
    lights.push_back(light);
  }

  // 8. Cameras.
  std::vector<CameraInfo> cameras;
  for (const json& entry : *lists["cameras"]) {
    const std::string what = "camera " + std::to_string(cameras.size());
    const json& c = r.entry(entry, what);
    CameraInfo info;
    info.projection = r.oneOf(c, "projection", {"perspective", "orthographic"}, what) == 1 ? Projection::Orthographic : Projection::Perspective;
    info.fov = toFloat(r.number(c, "fov", what));
    info.near = toFloat(r.number(c, "near", what));
    info.far = toFloat(r.number(c, "far", what));
    info.orthoHeight = toFloat(r.number(c, "orthoHeight", what));
    cameras.push_back(info);
  }

  // 9. Nodes, parents first; node 0 is the scene itself.
  auto scene = std::make_unique<Scene>();
  const auto& nodeList = *lists["nodes"];
  std::vector<Node*> nodes;
  std::vector<int> depth;
  for (size_t i = 0; i < nodeList.size(); ++i) {
    std::string what = "node " + std::to_string(i);
    const json& n = r.entry(nodeList[i], what);
    const std::string& name = r.string(n, "name", what);
    what += " (" + shortName(name) + ")";
    const double parent = r.number(n, "parent", what);
    if (i == 0 && parent != -1) r.fail(kJson, what + " has parent " + text(parent) + "; node 0 is the root, with parent -1.");
    if (i > 0 && (!isInteger(parent) || parent < 0 || parent >= static_cast<double>(i))) {
      r.fail(kRange, what + " has parent " + text(parent) + "; a parent is an earlier node (0 to " + std::to_string(i - 1) + ").");
    }
    const auto& matrix = r.list(n, "matrix", what);
    if (matrix.size() != 16) r.fail(kJson, what + " matrix has " + std::to_string(matrix.size()) + " entries, not 16.");
    glm::mat4 local;
    for (size_t k = 0; k < 16; ++k) local[static_cast<int>(k / 4)][static_cast<int>(k % 4)] = toFloat(r.numberValue(matrix[k], what + " matrix[" + std::to_string(k) + "]"));
    const bool visible = r.boolean(n, "visible", what);
    const bool castShadow = r.optionalBoolean(n, "castShadow", what, true);
    const bool receiveShadow = r.optionalBoolean(n, "receiveShadow", what, true);
    std::shared_ptr<Mesh> mesh;
    std::optional<Light> light;
    std::optional<CameraInfo> camera;
    if (const json* v = Reader::member(n, "mesh")) mesh = meshes[r.index(*v, meshes.size(), what + " mesh", "the file", "meshes")];
    if (const json* v = Reader::member(n, "light")) light = lights[r.index(*v, lights.size(), what + " light", "the file", "lights")];
    if (const json* v = Reader::member(n, "camera")) camera = cameras[r.index(*v, cameras.size(), what + " camera", "the file", "cameras")];
    std::optional<TransformRig> rig;
    if (const json* v = Reader::member(n, "rig")) {
      const std::string at = what + " rig";
      const json& g = r.entry(*v, at);
      rig.emplace();
      std::optional<glm::dvec3>* vectors[] = {&rig->translation, &rig->rotation, &rig->preRotation, &rig->postRotation, &rig->scale, &rig->scalingOffset, &rig->scalingPivot, &rig->rotationOffset, &rig->rotationPivot};
      int k = 0;
      for (const char* key : {"translation", "rotation", "preRotation", "postRotation", "scale", "scalingOffset", "scalingPivot", "rotationOffset", "rotationPivot"}) {
        if (Reader::member(g, key)) *vectors[k] = r.triple(g, key, at, "a vec3");
        ++k;
      }
      static const char* const kOrders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
      if (Reader::member(g, "eulerOrder")) rig->eulerOrder = kOrders[r.oneOf(g, "eulerOrder", {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}, at)];
      if (Reader::member(g, "inheritType")) {
        const double t = r.number(g, "inheritType", at);
        if (t != 0 && t != 1 && t != 2) r.fail(kRange, at + " inheritType is " + text(t) + "; it must be 0, 1 or 2.");
        rig->inheritType = static_cast<int>(t);
      }
    }
    const auto p = static_cast<size_t>(i == 0 ? 0 : parent);
    depth.push_back(i == 0 ? 0 : depth[p] + 1);
    // The readers walk the tree recursively (world matrices, drawing, destruction).
    if (depth.back() > kMaxDepth) r.fail(kLimit, what + " is " + std::to_string(depth.back()) + " levels below the root; readers take at most 1024.");

    Node* node = scene.get();
    if (i == 0) node->name = name;
    else node = &nodes[p]->add(std::make_unique<Node>(name));
    node->matrix = local;
    node->visible = visible;
    node->castShadow = castShadow;
    node->receiveShadow = receiveShadow;
    node->mesh = std::move(mesh);
    node->light = light;
    node->camera = camera;
    node->rig = std::move(rig);
    nodes.push_back(node);
  }

  // 10. Skins.
  for (const PendingSkin& k : pendingSkins) {
    for (size_t b = 0; b < k.bones->size(); ++b) k.mesh->skin->bones.push_back(nodes[r.index((*k.bones)[b], nodes.size(), k.what + " bone " + std::to_string(b), "the file", "nodes")]);
  }

  // 11. Clips.
  auto curve = [&](const json& v, const std::string& what) {
    const json& c = r.entry(v, what);
    const double count = r.number(c, "keys", what);
    if (!isInteger(count) || count < 0) r.fail(kRange, what + " keys is " + text(count) + "; it must be a whole number of at least 0.");
    const View data = r.view(c, "data", what);
    if (data.length != count * kCurveKeyBytes) r.fail(kRange, what + " has " + text(data.length) + " bytes of keys; " + text(count) + " keys need " + text(count * kCurveKeyBytes) + ".");
    auto extrapolation = [&](const char* key) {
      const std::string at = what + " " + key;
      const json& e = r.object(c, key, what);
      Extrapolation out;
      const ExtrapolationMode modes[] = {ExtrapolationMode::Constant, ExtrapolationMode::Repeat, ExtrapolationMode::RepeatRelative, ExtrapolationMode::Mirror, ExtrapolationMode::Slope};
      out.mode = modes[r.oneOf(e, "mode", {"constant", "repeat", "repeat-relative", "mirror", "slope"}, at)];
      const double repeat = r.number(e, "repeat", at);
      if (!isInteger(repeat) || repeat < -1) r.fail(kRange, at + " repeat is " + text(repeat) + "; it must be a whole number of at least -1.");
      out.repeat = repeat > 2147483647.0 ? 2147483647 : static_cast<int>(repeat);
      return out;
    };
    const Extrapolation pre = extrapolation("pre"), post = extrapolation("post");
    const double defaultValue = r.number(c, "default", what);
    r.take(data.length, what);
    const auto n = static_cast<size_t>(count);
    const std::uint8_t* b = r.bin + static_cast<size_t>(data.offset);
    CurveKeys keys;
    keys.times.resize(n);
    if (n) std::memcpy(keys.times.data(), b, n * 8);
    std::vector<float>* floats[] = {&keys.values, &keys.leftDx, &keys.leftDy, &keys.rightDx, &keys.rightDy};
    for (int a = 0; a < 5; ++a) {
      floats[a]->resize(n);
      if (n) std::memcpy(floats[a]->data(), b + n * 8 + static_cast<size_t>(a) * n * 4, n * 4);
    }
    keys.interpolation.resize(n);
    for (size_t k = 0; k < n; ++k) {
      const std::uint8_t mode = b[n * 28 + k];
      bool finite = std::isfinite(keys.times[k]);
      for (auto* a : floats) finite = finite && std::isfinite((*a)[k]);
      if (!finite || (k > 0 && keys.times[k] < keys.times[k - 1]) || mode > 3) r.fail(kRange, what + " key " + std::to_string(k) + " has a time out of order, a value that is not finite or an unknown interpolation.");
      keys.interpolation[k] = static_cast<Interpolation>(mode);
    }
    return AnimationCurve(std::move(keys), pre, post, defaultValue);
  };
  auto triple = [&](const json& o, const char* key, const std::string& what) -> std::optional<CurveTriple> {
    const json* v = Reader::member(o, key);
    if (!v) return std::nullopt;
    const std::string at = what + " " + key;
    if (!v->is_array() || v->size() != 3) r.fail(kJson, at + " is not a list of 3 curves.");
    CurveTriple t;
    for (size_t k = 0; k < 3; ++k)
      if (!(*v)[k].is_null()) t[k] = curve((*v)[k], at + " " + "XYZ"[k]);
    return t;
  };
  auto tracks = [&](const json& c, const char* key, const std::string& what) -> const json::array_t& {
    const auto& l = r.list(c, key, what);
    if (static_cast<double>(l.size()) > kMaxListLength) r.fail(kLimit, what + " \"" + key + "\" has " + std::to_string(l.size()) + " entries; readers take at most 1048576.");
    return l;
  };
  auto nodeWith = [&](const json& o, const std::string& what, const char* needs, auto has) {
    Node* node = nodes[r.index(r.present(o, "node", what, "a number"), nodes.size(), what + " node", "the file", "nodes")];
    if (!has(*node)) r.fail(kRange, what + " node names node " + shortName(node->name) + ", which has no " + needs + ".");
    return node;
  };
  for (size_t i = 0; i < clipList->size(); ++i) {
    std::string what = "clip " + std::to_string(i);
    const json& c = r.entry((*clipList)[i], what);
    auto clip = std::make_shared<Clip>();
    clip->name = r.string(c, "name", what);
    what += " (" + shortName(clip->name) + ")";
    clip->start = r.number(c, "start", what);
    clip->duration = r.number(c, "duration", what);
    if (clip->duration < 0) r.fail(kRange, what + " duration is " + text(clip->duration) + "; it must be at least 0.");
    clip->frameRate = r.number(c, "frameRate", what);
    if (!(clip->frameRate > 0)) r.fail(kRange, what + " frameRate is " + text(clip->frameRate) + "; it must be more than 0.");
    const auto& transforms = tracks(c, "transforms", what);
    for (size_t k = 0; k < transforms.size(); ++k) {
      const std::string at = what + " transform " + std::to_string(k);
      const json& t = r.entry(transforms[k], at);
      TransformTrack track{nodeWith(t, at, "rig", [](const Node& n) { return n.rig.has_value(); }), {}, {}, {}};
      track.translation = triple(t, "translation", at);
      track.rotation = triple(t, "rotation", at);
      track.scale = triple(t, "scale", at);
      clip->transforms.push_back(std::move(track));
    }
    const auto& weights = tracks(c, "weights", what);
    for (size_t k = 0; k < weights.size(); ++k) {
      const std::string at = what + " weight " + std::to_string(k);
      const json& w = r.entry(weights[k], at);
      Mesh* mesh = meshes[r.index(r.present(w, "mesh", at, "a number"), meshes.size(), at + " mesh", "the file", "meshes")].get();
      const size_t target = r.index(r.present(w, "target", at, "a number"), mesh->morphTargets.size(), at + " target", ("mesh " + shortName(mesh->name)).c_str(), "blend shapes");
      clip->weights.push_back({mesh, target, curve(r.present(w, "curve", at, "a curve"), at + " curve")});
    }
    const auto& lightTracks = tracks(c, "lights", what);
    for (size_t k = 0; k < lightTracks.size(); ++k) {
      const std::string at = what + " light " + std::to_string(k);
      const json& l = r.entry(lightTracks[k], at);
      LightTrack track{nodeWith(l, at, "light", [](const Node& n) { return n.light.has_value(); }), {}, {}};
      if (const json* v = Reader::member(l, "intensity")) track.intensity = curve(*v, at + " intensity");
      track.color = triple(l, "color", at);
      clip->lights.push_back(std::move(track));
    }
    const auto& cameraTracks = tracks(c, "cameras", what);
    for (size_t k = 0; k < cameraTracks.size(); ++k) {
      const std::string at = what + " camera " + std::to_string(k);
      const json& e = r.entry(cameraTracks[k], at);
      Node* node = nodeWith(e, at, "camera", [](const Node& n) { return n.camera.has_value(); });
      clip->cameras.push_back({node, curve(r.present(e, "fov", at, "a curve"), at + " fov")});
    }
    scene->clips.push_back(std::move(clip));
  }

  scene->updateWorldMatrix();
  // Deformed meshes in the pose the file's node matrices give.
  deformAll(*scene);
  return scene;
}

std::unique_ptr<Scene> readValoFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ValoError("FILE_READ", path + ": cannot open the file.");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto slash = path.find_last_of("/\\");
  return readValo(bytes, slash == std::string::npos ? path : path.substr(slash + 1));
}

}  // namespace valo
