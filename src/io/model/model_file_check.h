#pragma once
// What every reader checks before assimp sees a model file: assimp's
// importers allocate what a header claims, recurse without bound, follow
// cycles and spin on truncated headers (fuzzer findings; issue 22).

#include <filesystem>
#include <string>

namespace papilio::io {

// InputError "<what> <path> ..." unless the file exists and is regular, is at
// most 1 GiB, has an extension of kModelExtensions (model_formats.h), holds
// what its extension says (a GLB's header lengths within the file, a .gltf a
// JSON object) and has a structure within model_limits.h (model_structure.h).
// Interrupted on a stop request, even within a scan of a large file.
void check_model_file(const std::filesystem::path& path, const std::string& what);

}  // namespace papilio::io
