#include "io/model/model_import.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "base/input_error.h"
#include "io/image/image_decode.h"
#include "io/model/abandonable_call.h"
#include "io/model/scene_import.h"

namespace papilio::io {
namespace {

scene::Material default_material() {
  scene::Material material;
  material.name = "default";
  return material;
}

glm::mat4 to_glm(const aiMatrix4x4& m) {
  glm::mat4 out(1.0f);
  for (unsigned row = 0; row < 4; ++row) {
    for (unsigned col = 0; col < 4; ++col) {
      out[static_cast<int>(col)][static_cast<int>(row)] = m[row][col];  // glm is column-major
    }
  }
  return out;
}

// TWOSIDED is a bool buffer in glTF but an int in other formats: any non-zero byte counts.
bool read_two_sided(const aiMaterial& material) {
  const aiMaterialProperty* property = nullptr;
  if (aiGetMaterialProperty(&material, AI_MATKEY_TWOSIDED, &property) != AI_SUCCESS ||
      property == nullptr) {
    return false;
  }
  for (unsigned i = 0; i < property->mDataLength; ++i) {
    if (property->mData[i] != 0) return true;
  }
  return false;
}

class Converter {
 public:
  Converter(const aiScene& scene, std::filesystem::path model_path)
      : scene_(scene), model_path_(std::move(model_path)) {}

  scene::Model convert() {
    for (unsigned i = 0; i < scene_.mNumMaterials; ++i)
      model_.materials.push_back(material(*scene_.mMaterials[i]));
    if (model_.materials.empty()) model_.materials.push_back(default_material());
    for (unsigned i = 0; i < scene_.mNumMeshes; ++i)
      model_.meshes.push_back(mesh(*scene_.mMeshes[i]));
    if (scene_.mRootNode != nullptr) add_nodes(*scene_.mRootNode);
    return std::move(model_);
  }

 private:
  // Pre-order, parents before children, as a walk of the tree; a stack of its
  // own, since an FBX node chain can be many aiNodes per Model deep.
  void add_nodes(const aiNode& root) {
    std::vector<std::pair<const aiNode*, int>> pending{{&root, -1}};  // node, parent index
    while (!pending.empty()) {
      const auto [node, parent] = pending.back();
      pending.pop_back();
      const int index = static_cast<int>(model_.nodes.size());
      scene::ModelNode out;
      out.name = node->mName.C_Str();
      out.parent = parent;
      out.local_transform = to_glm(node->mTransformation);
      for (unsigned i = 0; i < node->mNumMeshes; ++i)
        out.meshes.push_back(static_cast<int>(node->mMeshes[i]));
      model_.nodes.push_back(std::move(out));
      for (unsigned i = node->mNumChildren; i-- > 0;)
        pending.emplace_back(node->mChildren[i], index);
    }
  }

  static scene::Mesh mesh(const aiMesh& in) {
    scene::Mesh out;
    out.name = in.mName.C_Str();
    out.material = static_cast<int>(in.mMaterialIndex);
    out.vertices.resize(in.mNumVertices);
    for (unsigned i = 0; i < in.mNumVertices; ++i) {
      scene::Vertex& v = out.vertices[i];
      v.position = {in.mVertices[i].x, in.mVertices[i].y, in.mVertices[i].z};
      if (in.mNormals != nullptr) v.normal = {in.mNormals[i].x, in.mNormals[i].y, in.mNormals[i].z};
      if (in.mTextureCoords[0] != nullptr)
        v.uv = {in.mTextureCoords[0][i].x, in.mTextureCoords[0][i].y};
    }
    out.indices.reserve(static_cast<std::size_t>(in.mNumFaces) * 3);
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3)
        continue;  // points and lines were sorted out; nothing else remains
      out.indices.insert(out.indices.end(), face.mIndices, face.mIndices + 3);
    }
    return out;
  }

  scene::Material material(const aiMaterial& in) {
    scene::Material out;
    aiString name;
    if (in.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();

    aiColor4D color(1.0f, 1.0f, 1.0f, 1.0f);
    if (in.Get(AI_MATKEY_BASE_COLOR, color) != AI_SUCCESS) {
      // Not a PBR source: the diffuse colour and the opacity stand in for it.
      if (in.Get(AI_MATKEY_COLOR_DIFFUSE, color) != AI_SUCCESS)
        color = aiColor4D(1.0f, 1.0f, 1.0f, 1.0f);
      float opacity = 1.0f;
      if (in.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) color.a *= opacity;
    }
    out.base_color = {color.r, color.g, color.b, color.a};
    out.double_sided = read_two_sided(in);

    aiString alpha_mode;
    if (in.Get(AI_MATKEY_GLTF_ALPHAMODE, alpha_mode) == AI_SUCCESS &&
        std::strcmp(alpha_mode.C_Str(), "MASK") == 0) {
      float cutoff = 0.5f;  // glTF's default for MASK
      in.Get(AI_MATKEY_GLTF_ALPHACUTOFF, cutoff);
      out.alpha_cutoff = cutoff;
    }

    aiString texture_path;
    if (in.GetTexture(aiTextureType_BASE_COLOR, 0, &texture_path) == AI_SUCCESS ||
        in.GetTexture(aiTextureType_DIFFUSE, 0, &texture_path) == AI_SUCCESS) {
      out.texture = texture(texture_path.C_Str());
    }
    return out;
  }

  int texture(const std::string& reference) {
    if (reference.empty()) return -1;
    if (const auto found = texture_index_.find(reference); found != texture_index_.end())
      return found->second;
    const int index = static_cast<int>(model_.textures.size());
    model_.textures.push_back(load_texture(reference));
    texture_index_.emplace(reference, index);
    return index;
  }

  Image load_texture(const std::string& reference) const {
    const std::string what = "'" + reference + "' in model " + model_path_.string();
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(reference.c_str())) {
      if (embedded->mHeight == 0) {  // compressed (PNG/JPEG): mWidth is the byte count
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(embedded->pcData);
        return decode_image(std::span(bytes, embedded->mWidth), "embedded texture " + what);
      }
      Image out;
      out.width = static_cast<int>(embedded->mWidth);
      out.height = static_cast<int>(embedded->mHeight);
      const std::size_t texels = static_cast<std::size_t>(embedded->mWidth) * embedded->mHeight;
      out.rgba.reserve(texels * 4);
      for (std::size_t i = 0; i < texels; ++i) {
        const aiTexel& t = embedded->pcData[i];
        out.rgba.insert(out.rgba.end(), {t.r, t.g, t.b, t.a});
      }
      return out;
    }
    if (!reference.empty() && reference[0] == '*') {
      throw InputError("model " + model_path_.string() + " refers to embedded texture " +
                       reference + " but holds only " + std::to_string(scene_.mNumTextures) +
                       " embedded textures");
    }
    std::filesystem::path file(reference);
    if (file.is_relative()) file = model_path_.parent_path() / file;
    return read_image_file(file);
  }

  const aiScene& scene_;
  std::filesystem::path model_path_;
  scene::Model model_;
  std::map<std::string, int> texture_index_;
};

}  // namespace

scene::Model load_model(const std::filesystem::path& path) {
  check_model_file(path, "model file");
  // No PreTransformVertices / OptimizeGraph: the animation needs the body and wing nodes.
  const unsigned flags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                         aiProcess_FlipUVs | aiProcess_ValidateDataStructure;
  const ImportedScene scene = import_scene(path, flags, "model file", [](Assimp::Importer& i) {
    // Points and lines have no place in a shaded mesh: drop them during SortByPType.
    i.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  });
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw InputError("model file " + path.string() +
                     " cannot be read by assimp: it reads the file as incomplete (no mesh, "
                     "or a mesh it could not finish)");
  }
  // Decoding textures takes a while too: on a worker that owns the scene.
  auto model = std::make_shared<scene::Model>();
  detail::run_abandonable([scene, path, model] { *model = Converter(*scene, path).convert(); });
  return std::move(*model);
}

}  // namespace papilio::io
