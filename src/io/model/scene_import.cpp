#include "io/model/scene_import.h"

#include <assimp/postprocess.h>
#include <assimp/Importer.hpp>

#include "base/input_error.h"
#include "io/model/abandonable_call.h"

namespace papilio::io {

namespace {

// What each mesh's primitive-type flags say, recomputed from its faces. assimp's
// post-processing trusts the flags and asserts (aborts) when they are wrong; its
// validation checks faces only against flags already set, and the importers'
// unset flags are filled in after it: a PLY face of no vertices passed as a
// polygon and aborted the triangulation (found by the fuzzer). A face of no
// vertices keeps the polygon flag, which the second validation refuses.
void reconcile_primitive_types(aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    aiMesh& mesh = *scene.mMeshes[m];
    unsigned types = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const unsigned n = mesh.mFaces[f].mNumIndices;
      types |= n == 1   ? aiPrimitiveType_POINT
               : n == 2 ? aiPrimitiveType_LINE
               : n == 3 ? aiPrimitiveType_TRIANGLE
                        : aiPrimitiveType_POLYGON;
    }
    mesh.mPrimitiveTypes = types;
  }
}

}  // namespace

namespace detail {
// Everything the worker touches: it may outlive the caller that gave up on it.
struct ImportJob {
  std::string path;
  unsigned flags = 0;
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  std::string error;
};
}  // namespace detail

ImportedScene::ImportedScene(std::shared_ptr<const detail::ImportJob> job)
    : job_(std::move(job)), scene_(job_->scene) {}

ImportedScene import_scene(const std::filesystem::path& path, unsigned flags,
                           const std::string& what,
                           const std::function<void(Assimp::Importer&)>& configure) {
  auto job = std::make_shared<detail::ImportJob>();
  job->path = path.string();
  job->flags = flags;
  if (configure) configure(job->importer);
  detail::run_abandonable([job] {
    // Read and validate first; post-process (validating again, now that the
    // face checks apply) once the flags are set right.
    const unsigned validate = job->flags & aiProcess_ValidateDataStructure;
    job->scene = job->importer.ReadFile(job->path, validate);
    if (job->scene != nullptr && (job->flags & ~validate) != 0) {
      reconcile_primitive_types(*const_cast<aiScene*>(job->scene));  // the importer's own scene
      job->scene = job->importer.ApplyPostProcessing(job->flags);
    }
    if (job->scene == nullptr) job->error = job->importer.GetErrorString();
  });
  if (job->scene == nullptr || job->scene->mRootNode == nullptr)
    throw InputError(what + " " + path.string() + " cannot be read by assimp: " +
                     (job->error.empty() ? std::string("it holds no node") : job->error));
  return ImportedScene(std::move(job));
}

}  // namespace papilio::io
