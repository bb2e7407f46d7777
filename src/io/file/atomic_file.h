#pragma once
// Whole-file writes that are never seen half done: the bytes go to a unique
// temporary file in the target's folder (io/file/staging.h names it), are flushed to disk, and then
// rename(2) puts them in place. A reader (a compositor watching the folder, a
// resumed render checking which frames exist) sees the old file, the new file,
// or nothing; never a truncated PNG, even if the process is killed mid-write.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

namespace papilio::io {

// Throws papilio::InputError when the folder is missing, is not a folder, is
// not writable, or the target names a folder (the user's output path is
// wrong); EnvironmentError for other failures (disk full, I/O error). On
// any failure the temporary file is removed and an existing target is left
// untouched.
void write_file_atomically(const std::filesystem::path& target,
                           std::span<const std::uint8_t> bytes);
void write_file_atomically(const std::filesystem::path& target, std::string_view text);

}  // namespace papilio::io
