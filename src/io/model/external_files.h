#pragma once
// Internal to io/model: the files a model names that assimp opens itself (a
// glTF's buffers and images, an OBJ's material libraries). assimp opens them
// with a blocking read: a FIFO of that name would hang the import (issue 22),
// so each that exists must be a regular file. A missing one is left to
// assimp, whose message names it.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace papilio::io::detail {

// More names than this is not a model but a file list.
inline constexpr std::size_t kMaxExternalFiles = 4096;

struct ExternalFile {
  std::string role;       // "buffer 0", "image 3", "material library"
  std::string reference;  // as the model spells it, relative to its folder
};

// "buf%20a.bin" -> "buf a.bin" (RFC 3986 §2.1); malformed escapes stay as written.
std::string percent_decoded(std::string_view uri);

// InputError "<source>: <role> names '<reference>' (<path>), which is a
// folder|not a regular file; ..." for the first that exists and is no file.
void check_external_files(const std::filesystem::path& folder, std::span<const ExternalFile> files,
                          const std::string& source);

}  // namespace papilio::io::detail
