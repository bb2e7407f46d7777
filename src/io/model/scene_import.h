#pragma once
// Reading a model file through assimp where a stop request can abandon it:
// an import that hangs or crawls (a hostile file) still ends the command
// within a second, with 130/143 (DESIGN.md). For every reader that imports
// through assimp (models, cameras, guides).

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <assimp/scene.h>

namespace Assimp {
class Importer;
}

namespace papilio::io {

namespace detail {
struct ImportJob;
}

// An imported scene and the importer that owns it.
class ImportedScene {
 public:
  explicit ImportedScene(std::shared_ptr<const detail::ImportJob> job);
  const aiScene& operator*() const { return *scene_; }
  const aiScene* operator->() const { return scene_; }

 private:
  std::shared_ptr<const detail::ImportJob> job_;
  const aiScene* scene_;
};

// assimp's ReadFile(path, flags) on a worker thread (detail::run_abandonable),
// after `configure` has set the importer's properties. Throws Interrupted on a
// stop request, within 50 ms, however long assimp takes; InputError "<what>
// <path> cannot be read by assimp: <its error>" when it yields no scene or
// no root node. Check the file first (check_model_file): assimp's importers
// are not safe on every input.
ImportedScene import_scene(const std::filesystem::path& path, unsigned flags,
                           const std::string& what,
                           const std::function<void(Assimp::Importer&)>& configure = {});

}  // namespace papilio::io
