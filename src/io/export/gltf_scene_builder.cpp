#include "io/export/gltf_scene_builder.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/scene.h>

#include "io/image/png_encoder.h"

namespace papilio::io::detail {
namespace {

scene::Material default_material() {
  scene::Material material;
  material.name = "default";
  return material;
}

aiMatrix4x4 to_assimp(const glm::mat4& m) {
  aiMatrix4x4 out;
  for (unsigned row = 0; row < 4; ++row) {
    for (unsigned col = 0; col < 4; ++col) {
      out[row][col] = m[static_cast<int>(col)][static_cast<int>(row)];  // glm is column-major
    }
  }
  return out;
}

template <typename T>
T* new_array(std::size_t count) {
  return count == 0 ? nullptr : new T[count];
}

aiMesh* build_mesh(const scene::Mesh& in, std::size_t material_count) {
  if (in.indices.size() % 3 != 0) {
    throw std::runtime_error("mesh '" + in.name + "' has " + std::to_string(in.indices.size()) +
                             " indices, not a multiple of 3");
  }
  auto* out = new aiMesh();
  out->mName = aiString(in.name);
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mMaterialIndex = in.material >= 0 && static_cast<std::size_t>(in.material) < material_count
                            ? static_cast<unsigned>(in.material)
                            : 0u;
  const std::size_t n = in.vertices.size();
  out->mNumVertices = static_cast<unsigned>(n);
  out->mVertices = new_array<aiVector3D>(n);
  out->mNormals = new_array<aiVector3D>(n);
  out->mTextureCoords[0] = new_array<aiVector3D>(n);
  out->mNumUVComponents[0] = 2;
  for (std::size_t i = 0; i < n; ++i) {
    const scene::Vertex& v = in.vertices[i];
    out->mVertices[i] = aiVector3D(v.position.x, v.position.y, v.position.z);
    out->mNormals[i] = aiVector3D(v.normal.x, v.normal.y, v.normal.z);
    // assimp keeps UV origin bottom-left (its glTF exporter flips back); ours is top-left.
    out->mTextureCoords[0][i] = aiVector3D(v.uv.x, 1.0f - v.uv.y, 0.0f);
  }
  const std::size_t faces = in.indices.size() / 3;
  out->mNumFaces = static_cast<unsigned>(faces);
  out->mFaces = new_array<aiFace>(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    aiFace& face = out->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t index = in.indices[f * 3 + k];
      if (index >= n) {
        delete out;
        throw std::runtime_error("mesh '" + in.name + "' index " + std::to_string(index) +
                                 " is out of range");
      }
      face.mIndices[k] = index;
    }
  }
  return out;
}

aiMaterial* build_material(const scene::Material& in, std::size_t texture_count) {
  auto* out = new aiMaterial();
  const aiString name(in.name);
  out->AddProperty(&name, AI_MATKEY_NAME);
  const aiColor4D color(in.base_color.r, in.base_color.g, in.base_color.b, in.base_color.a);
  out->AddProperty(&color, 1, AI_MATKEY_BASE_COLOR);
  out->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);
  const int two_sided = in.double_sided ? 1 : 0;
  out->AddProperty(&two_sided, 1, AI_MATKEY_TWOSIDED);
  if (in.alpha_cutoff > 0.0f) {
    const aiString mask("MASK");
    out->AddProperty(&mask, AI_MATKEY_GLTF_ALPHAMODE);
    out->AddProperty(&in.alpha_cutoff, 1, AI_MATKEY_GLTF_ALPHACUTOFF);
  }
  if (in.texture >= 0 && static_cast<std::size_t>(in.texture) < texture_count) {
    std::string star_index(1, '*');  // assimp's embedded-texture reference "*N"
    star_index +=
        std::to_string(in.texture);  // (appended, not "*" + ...: GCC 12 -Wrestrict false positive)
    const aiString reference(star_index);
    out->AddProperty(&reference, AI_MATKEY_TEXTURE(aiTextureType_BASE_COLOR, 0));
  }
  return out;
}

aiTexture* build_texture(const Image& in, std::size_t index) {
  const std::vector<std::uint8_t> png = encode_png(in, /*with_alpha=*/true, kTextureDeflateLevel);
  auto* out = new aiTexture();
  out->mWidth = static_cast<unsigned>(png.size());  // compressed: mWidth is the byte count
  out->mHeight = 0;
  std::strncpy(out->achFormatHint, "png", HINTMAXTEXTURELEN - 1);
  out->mFilename = aiString("texture_" + std::to_string(index) + ".png");
  out->pcData = new aiTexel[(png.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)];
  std::memcpy(out->pcData, png.data(), png.size());
  return out;
}

aiNode* build_node(const scene::Model& model, const std::vector<std::vector<int>>& children,
                   int index, const std::string& prefix) {
  const scene::ModelNode& in = model.nodes[static_cast<std::size_t>(index)];
  auto* out = new aiNode(prefix + in.name);
  out->mTransformation = to_assimp(in.local_transform);
  std::vector<unsigned> meshes;
  for (const int mesh : in.meshes) {
    if (mesh >= 0 && static_cast<std::size_t>(mesh) < model.meshes.size())
      meshes.push_back(static_cast<unsigned>(mesh));
  }
  out->mNumMeshes = static_cast<unsigned>(meshes.size());
  out->mMeshes = new_array<unsigned>(meshes.size());
  std::copy(meshes.begin(), meshes.end(), out->mMeshes);
  std::vector<aiNode*> kids;
  for (const int child : children[static_cast<std::size_t>(index)])
    kids.push_back(build_node(model, children, child, prefix));
  if (!kids.empty()) out->addChildren(static_cast<unsigned>(kids.size()), kids.data());
  return out;
}

// The model's roots under `parent`, their names prefixed.
void add_roots(aiNode& parent, const scene::Model& model,
               const std::vector<std::vector<int>>& children, const std::vector<int>& roots,
               const std::string& prefix) {
  std::vector<aiNode*> kids;
  for (const int root : roots) kids.push_back(build_node(model, children, root, prefix));
  if (!kids.empty()) parent.addChildren(static_cast<unsigned>(kids.size()), kids.data());
}

}  // namespace

void AiSceneDeleter::operator()(aiScene* scene) const { delete scene; }

AiScenePtr build_ai_scene(const scene::Model& model, const std::vector<NodeCopy>& copies) {
  AiScenePtr scene(new aiScene());
  // Indices share vertices; tell the exporter's preprocessing so.
  scene->mFlags |= AI_SCENE_FLAGS_NON_VERBOSE_FORMAT;

  std::vector<scene::Material> materials = model.materials;
  if (materials.empty()) materials.push_back(default_material());  // glTF meshes need one
  scene->mNumMaterials = static_cast<unsigned>(materials.size());
  scene->mMaterials = new aiMaterial*[materials.size()]();
  for (std::size_t i = 0; i < materials.size(); ++i) {
    scene->mMaterials[i] = build_material(materials[i], model.textures.size());
  }

  scene->mNumTextures = static_cast<unsigned>(model.textures.size());
  scene->mTextures = new_array<aiTexture*>(model.textures.size());
  for (std::size_t i = 0; i < model.textures.size(); ++i) scene->mTextures[i] = nullptr;
  for (std::size_t i = 0; i < model.textures.size(); ++i)
    scene->mTextures[i] = build_texture(model.textures[i], i);

  scene->mNumMeshes = static_cast<unsigned>(model.meshes.size());
  scene->mMeshes = new_array<aiMesh*>(model.meshes.size());
  for (std::size_t i = 0; i < model.meshes.size(); ++i) scene->mMeshes[i] = nullptr;
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    scene->mMeshes[i] = build_mesh(model.meshes[i], materials.size());
  }

  std::vector<std::vector<int>> children(model.nodes.size());
  std::vector<int> roots;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const int parent = model.nodes[i].parent;
    if (parent >= static_cast<int>(i)) {
      throw std::runtime_error("node '" + model.nodes[i].name + "' has parent " +
                               std::to_string(parent) +
                               "; parents must come before their children");
    }
    (parent < 0 ? roots : children[static_cast<std::size_t>(parent)])
        .push_back(static_cast<int>(i));
  }
  if (!copies.empty()) {
    scene->mRootNode = new aiNode("flock");
    std::vector<aiNode*> groups;
    for (const NodeCopy& copy : copies) {
      groups.push_back(new aiNode(copy.name));
      std::vector<int> own;
      for (const int root : roots)
        if (root >= copy.first_node && root < copy.node_end) own.push_back(root);
      add_roots(*groups.back(), model, children, own, copy.name + "_");
    }
    scene->mRootNode->addChildren(static_cast<unsigned>(groups.size()), groups.data());
  } else if (roots.size() == 1) {
    scene->mRootNode = build_node(model, children, roots.front(), "");
  } else {
    scene->mRootNode = new aiNode("root");
    add_roots(*scene->mRootNode, model, children, roots, "");
  }
  return scene;
}

}  // namespace papilio::io::detail
