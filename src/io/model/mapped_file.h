#pragma once
// Internal to io/model: a file's bytes, mapped read-only, for the structure
// checks that look at a whole model file (up to 1 GiB) without copying it.

#include <filesystem>
#include <string>
#include <string_view>

namespace papilio::io::detail {

class MappedFile {
 public:
  // InputError "<what> <path> cannot be opened" when it cannot be read;
  // EnvironmentError when the machine cannot map it.
  MappedFile(const std::filesystem::path& path, const std::string& what);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace papilio::io::detail
