#include "io/file/staging.h"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <system_error>

#include "base/input_error.h"
#include "io/file/file_names.h"

namespace papilio::io {

std::string temporary_name_prefix(const std::filesystem::path& target) {
  // The name is cut to 200 bytes so the suffix ".tmp-<pid>-<n>" stays within
  // NAME_MAX (255): a legal 250-byte output name must not fail for its temporary.
  constexpr std::size_t kMaxNameBytes = 200;
  // Built with append: GCC 12 at -O3 flags "." + name with a false -Wrestrict.
  std::string prefix(1, '.');
  prefix.append(target.filename().string().substr(0, kMaxNameBytes));
  prefix.append(".tmp-");
  return prefix;
}

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  // pid keeps processes apart; the counter keeps this process's threads apart.
  static std::atomic<std::uint64_t> counter{0};
  std::string name = temporary_name_prefix(target);
  name.append(std::to_string(::getpid()));
  name.push_back('-');
  name.append(std::to_string(counter.fetch_add(1)));
  return folder_of(target) / name;
}

StagingFolder::StagingFolder(const std::filesystem::path& target) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path candidate = temporary_path_for(target);
    std::error_code error;
    if (std::filesystem::create_directory(candidate, error)) {
      path_ = candidate;
      return;
    }
    if (error) {
      throw InputError("cannot create a temporary folder in the output folder \"" +
                       folder_of(target).string() + "\" (" + error.message() +
                       "); the output folder must be writable");
    }
  }
  throw std::runtime_error("cannot find a free temporary folder name in " +
                           folder_of(target).string());
}

StagingFolder::~StagingFolder() {
  std::error_code ignored;  // cleaning up, possibly while an error unwinds
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace papilio::io
