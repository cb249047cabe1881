#include "fbx/assimp_scene.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>

#include "errors.h"
#include "fbx/axes.h"
#include "fbx/fbx_check.h"
#include "fbx/textures.h"
#include "fbx/weld.h"
#include "image/decode.h"

namespace valo {

namespace {

/** FBX colours are sRGB; valo's materials and lights are linear, as the TS bridge makes them. */
float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
glm::vec3 linear(const aiColor3D& c) { return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)}; }

/** The file's axes from Assimp's copy of GlobalSettings (fbx/axes.h); Assimp leaves FBX axes alone. */
glm::mat4 fileAxes(const aiScene* s) {
  int up = 1, upSign = 1, front = 2, frontSign = 1, coord = 0, coordSign = 1;
  if (const aiMetadata* m = s->mMetaData) {
    m->Get("UpAxis", up);
    m->Get("UpAxisSign", upSign);
    m->Get("FrontAxis", front);
    m->Get("FrontAxisSign", frontSign);
    m->Get("CoordAxis", coord);
    m->Get("CoordAxisSign", coordSign);
  }
  return axisConversion(up, upSign, front, frontSign, coord, coordSign);
}

glm::mat4 toGlm(const aiMatrix4x4& m) {
  // Assimp's matrices are row-major; GLM's are column-major.
  glm::mat4 out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = m[r][c];
  return out;
}

struct Loader {
  const aiScene* scene;
  std::string dir;
  std::string file;
  std::vector<std::shared_ptr<Material>> materials;
  std::map<std::string, std::shared_ptr<TextureSource>> textures;

  std::shared_ptr<TextureSource> texture(const aiMaterial* m, aiTextureType type, ColorSpace space) {
    aiString path;
    if (m->GetTexture(type, 0, &path) != AI_SUCCESS) return nullptr;
    const std::string p = path.C_Str();
    const std::string key = p + (space == ColorSpace::Srgb ? "#srgb" : "#linear");
    if (auto it = textures.find(key); it != textures.end()) return it->second;
    RawImage image;
    try {
      if (const aiTexture* t = scene->GetEmbeddedTexture(p.c_str())) {
        if (t->mHeight == 0) image = decodeImage(reinterpret_cast<const std::uint8_t*>(t->pcData), t->mWidth, p);
        else {
          // Raw texels: the sides as GL takes them, and width * height * 4 bytes exactly (an
          // unsigned product could wrap and leave the renderer reading past the pixels).
          if (t->mWidth > 16384 || t->mHeight > 16384) {
            throw ValoError("IMAGE_DECODE", p + ": an embedded texture of " + std::to_string(t->mWidth) + "x" + std::to_string(t->mHeight) + " texels; sides go up to 16384");
          }
          image.width = static_cast<int>(t->mWidth);
          image.height = static_cast<int>(t->mHeight);
          const size_t texels = static_cast<size_t>(t->mWidth) * t->mHeight;
          image.data.resize(texels * 4);
          for (size_t i = 0; i < texels; ++i) {
            const aiTexel& x = t->pcData[i];
            std::uint8_t* out = &image.data[i * 4];
            out[0] = x.r, out[1] = x.g, out[2] = x.b, out[3] = x.a;
          }
        }
      } else {
        // The path as written, relative to the model, then the base name beside it.
        std::string refused;
        auto found = findTextureBeside(dir, p, &refused);
        if (found) image = decodeImage(found->bytes.data(), found->bytes.size(), found->name);
        if (!found && !refused.empty()) throw ValoError("FBX_TEXTURE_MISSING", p + ": " + refused + " was not read: " + TEXTURE_FOLDER_RULE);
        if (!found) throw ValoError("FBX_TEXTURE_MISSING", p + ": texture not found beside the model");
      }
    } catch (const std::exception& e) {  // ValoError, and I/O errors of the image file
      std::cerr << "valo: warning: " << file << ": " << e.what() << "; a checker is shown instead.\n";
      image = missingTextureChecker();
    }
    auto s = std::make_shared<TextureSource>();
    s->name = baseName(p);
    s->width = image.width;
    s->height = image.height;
    s->pixels = std::move(image.data);
    s->colorSpace = space;
    textures[key] = s;
    return s;
  }

  void loadMaterials() {
    for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
      const aiMaterial* m = scene->mMaterials[i];
      auto mat = std::make_shared<Material>();
      aiString name;
      if (m->Get(AI_MATKEY_NAME, name) == AI_SUCCESS) mat->name = name.C_Str();
      aiColor3D c;
      if (m->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) mat->diffuse = linear(c);
      mat->ambient = mat->diffuse;
      if (m->Get(AI_MATKEY_COLOR_AMBIENT, c) == AI_SUCCESS && (c.r > 0 || c.g > 0 || c.b > 0)) mat->ambient = linear(c);
      if (m->Get(AI_MATKEY_COLOR_SPECULAR, c) == AI_SUCCESS) mat->specular = linear(c);
      if (m->Get(AI_MATKEY_COLOR_EMISSIVE, c) == AI_SUCCESS) mat->emissive = linear(c);
      float f = 0;
      if (m->Get(AI_MATKEY_SHININESS, f) == AI_SUCCESS && f > 0) mat->shininess = f;
      if (m->Get(AI_MATKEY_OPACITY, f) == AI_SUCCESS) mat->opacity = std::clamp(f, 0.0f, 1.0f);
      int twoSided = 0;
      if (m->Get(AI_MATKEY_TWOSIDED, twoSided) == AI_SUCCESS) mat->doubleSided = twoSided != 0;
      if (auto t = texture(m, aiTextureType_DIFFUSE, ColorSpace::Srgb)) mat->maps[MapSlot::Diffuse] = t;
      if (auto t = texture(m, aiTextureType_NORMALS, ColorSpace::Linear)) mat->maps[MapSlot::Normal] = t;
      else if (auto b = texture(m, aiTextureType_HEIGHT, ColorSpace::Linear)) mat->maps[MapSlot::Bump] = b;
      if (auto t = texture(m, aiTextureType_SPECULAR, ColorSpace::Srgb)) mat->maps[MapSlot::Specular] = t;
      if (auto t = texture(m, aiTextureType_EMISSIVE, ColorSpace::Srgb)) mat->maps[MapSlot::Emissive] = t;
      if (auto t = texture(m, aiTextureType_OPACITY, ColorSpace::Linear)) mat->maps[MapSlot::Opacity] = t;
      materials.push_back(std::move(mat));
    }
    if (materials.empty()) materials.push_back(std::make_shared<Material>());
  }

  /** The node's meshes as one valo Mesh: shared layout, one submesh per Assimp mesh. */
  std::shared_ptr<Mesh> mesh(const aiNode* node) {
    bool uv = false, color = false;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
      uv = uv || m->HasTextureCoords(0);
      color = color || m->HasVertexColors(0);
    }
    auto out = std::make_shared<Mesh>();
    out->name = node->mName.C_Str();
    Geometry& g = *out->geometry;
    const GLuint offset = static_cast<GLuint>(meshLayout(g, uv, color) * 4);
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    std::map<unsigned, int> materialSlot;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
      if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      const auto base = static_cast<std::uint32_t>(vertices.size() / (offset / 4));
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D& p = m->mVertices[v];
        vertices.insert(vertices.end(), {p.x, p.y, p.z});
        g.bounds.expand({p.x, p.y, p.z});
        const aiVector3D n = m->HasNormals() ? m->mNormals[v] : aiVector3D(0, 0, 1);
        vertices.insert(vertices.end(), {n.x, n.y, n.z});
        if (uv) {
          const aiVector3D t = m->HasTextureCoords(0) ? m->mTextureCoords[0][v] : aiVector3D(0, 0, 0);
          vertices.insert(vertices.end(), {t.x, t.y});
        }
        if (color) {
          const aiColor4D c = m->HasVertexColors(0) ? m->mColors[0][v] : aiColor4D(1, 1, 1, 1);
          vertices.insert(vertices.end(), {c.r, c.g, c.b, c.a});
        }
      }
      const int start = static_cast<int>(indices.size());
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines from mixed meshes
        for (int c = 0; c < 3; ++c) indices.push_back(base + face.mIndices[c]);
      }
      const unsigned mi = m->mMaterialIndex < materials.size() ? m->mMaterialIndex : 0;
      auto [it, inserted] = materialSlot.try_emplace(mi, static_cast<int>(out->materials.size()));
      if (inserted) out->materials.push_back(materials[mi]);
      out->submeshes.push_back({start, static_cast<int>(indices.size()) - start, it->second});
    }
    if (indices.empty()) return nullptr;
    packGeometry(g, vertices, offset / 4, indices);
    return out;
  }

  void fill(Node& node, const aiNode* n) {
    Node* out = &node;
    out->matrix = toGlm(n->mTransformation);
    if (n->mNumMeshes) out->mesh = mesh(n);
    for (unsigned i = 0; i < scene->mNumLights; ++i) {
      const aiLight* l = scene->mLights[i];
      if (l->mName != n->mName) continue;
      Light light;
      light.color = glm::dvec3(linear(l->mColorDiffuse));
      light.intensity = 1;
      light.direction = {l->mDirection.x, l->mDirection.y, l->mDirection.z};
      if (light.direction == glm::vec3(0.0f)) light.direction = {0, 0, -1};
      light.attenuation = {l->mAttenuationConstant, l->mAttenuationLinear, l->mAttenuationQuadratic};
      if (light.attenuation == glm::vec3(0.0f)) light.attenuation = {1, 0, 0};
      switch (l->mType) {
        case aiLightSource_DIRECTIONAL: light.kind = LightKind::Directional; break;
        case aiLightSource_SPOT:
          light.kind = LightKind::Spot;
          light.innerAngle = static_cast<float>(l->mAngleInnerCone * 90 / M_PI);
          light.outerAngle = static_cast<float>(l->mAngleOuterCone * 90 / M_PI);
          break;
        case aiLightSource_AMBIENT: light.kind = LightKind::Ambient; break;
        default: light.kind = LightKind::Point; break;
      }
      out->light = light;
    }
    for (unsigned i = 0; i < n->mNumChildren; ++i) {
      auto child = std::make_unique<Node>(n->mChildren[i]->mName.C_Str());
      fill(*child, n->mChildren[i]);
      out->add(std::move(child));
    }
  }
};

}  // namespace

std::unique_ptr<Scene> loadAssimpScene(const std::string& path) {
  const std::string file = baseName(path);
  // FBX is checked before Assimp sees it (fbx/fbx_check.h), and Assimp then reads the very
  // bytes that were checked, from memory. Other formats go to Assimp by path: they may name
  // files beside them (an OBJ's .mtl, a glTF's .bin).
  const auto dot = path.find_last_of('.');
  const bool namedFbx = dot != std::string::npos && path.find_first_of("/\\", dot) == std::string::npos && lowerCase(path.substr(dot)) == ".fbx";
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || !std::filesystem::is_regular_file(path, ec)) throw ValoError("FILE_READ", file + ": cannot open the file (" + path + ").");
  const auto readUpTo = [&](std::vector<std::uint8_t>& into, std::size_t n) {
    const std::size_t had = into.size();
    into.resize(had + n);
    in.read(reinterpret_cast<char*>(into.data() + had), static_cast<std::streamsize>(n));
    into.resize(had + static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw ValoError("FILE_READ", file + ": cannot read the file (" + path + ").");
  };
  // The head says whether this is FBX; only then is the whole file read.
  std::vector<std::uint8_t> bytes;
  readUpTo(bytes, 4096);
  FbxKind kind = sniffFbx(bytes.data(), bytes.size(), namedFbx);
  if (kind != FbxKind::Other) {
    const auto size = std::filesystem::file_size(path, ec);
    while (in) readUpTo(bytes, ec || size <= bytes.size() ? std::size_t{1} << 20 : static_cast<std::size_t>(size - bytes.size()));
    kind = checkFbx(bytes.data(), bytes.size(), file, namedFbx);
  }
  in.close();
  Assimp::Importer importer;
  // Welding by exact equality of every attribute keeps per-polygon-vertex seams.
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenNormals | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const aiScene* s = kind == FbxKind::Other ? importer.ReadFile(path, flags) : importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, "fbx");
  std::vector<std::uint8_t>().swap(bytes);  // Assimp is done with them; the scene is what is kept
  if (!s || !s->mRootNode) {
    throw ValoError("FBX_PARSE", file + ": Assimp could not read this file (" + importer.GetErrorString() + "). It may be damaged; re-export it as binary FBX 7.x, or convert it with `npx valo convert`.");
  }
  const auto slash = path.find_last_of("/\\");
  Loader loader{s, slash == std::string::npos ? "." : path.substr(0, slash), file, {}, {}};
  loader.loadMaterials();
  auto scene = std::make_unique<Scene>(file);
  // The file's root goes under a node that carries the axis conversion, as in the TS bridge.
  auto root = std::make_unique<Node>(s->mRootNode->mName.C_Str());
  loader.fill(*root, s->mRootNode);
  scene->matrix = fileAxes(s);
  scene->add(std::move(root));
  scene->updateWorldMatrix();
  return scene;
}

}  // namespace valo
