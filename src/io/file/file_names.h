#pragma once
// Small facts about output paths that several writers need.

#include <filesystem>
#include <string>

namespace papilio::io {

// The folder a file goes to: its parent, or "." for a bare file name.
std::filesystem::path folder_of(const std::filesystem::path& file);

// ASCII letters lowercased (file extensions, format names).
std::string lowercase_ascii(std::string text);

// The path in double quotes, for messages ("renders/x").
std::string in_quotes(const std::filesystem::path& path);

// The extension with its dot, lowercased (".PNG" -> ".png"); empty when there is none.
std::string lowercase_extension(const std::filesystem::path& file);

}  // namespace papilio::io
