#pragma once
// Output folders, checked before any work starts.

#include <filesystem>

namespace papilio::io {

// Creates `folder` and any missing parents (as Blender does for its output
// path), then checks it can be written. InputError naming the folder when a
// part of the path is a file, or a folder cannot be created or written; the
// folders it created are removed again then, so a failure leaves nothing.
void prepare_output_folder(const std::filesystem::path& folder);

// InputError naming the folder when it is missing, is not a folder, or cannot
// be written to (tested by creating and removing a probe file, so it is right
// under root and on read-only mounts).
void check_output_folder(const std::filesystem::path& folder);

}  // namespace papilio::io
