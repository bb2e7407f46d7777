#pragma once
// Reading a user's text input (a scene, a control schedule, a guide curve):
// only a regular file (a FIFO would block, /dev/zero never ends) of bounded size.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace papilio::io {

// `what` names the file's role in messages ("scene file", "control schedule").
// InputError when the file is missing, not regular, larger than max_bytes or unreadable.
std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                           std::string_view what);

}  // namespace papilio::io
