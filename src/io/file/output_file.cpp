#include "io/file/output_file.h"

#include <system_error>

#include "base/environment_error.h"
#include "base/input_error.h"
#include "io/file/file_names.h"
#include "io/file/output_folder.h"
#include "io/file/staging.h"

namespace papilio::io {
void check_output_file(const std::filesystem::path& file, std::string_view what) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error))
    throw InputError(std::string(what) + " " + file.string() +
                     " is an existing folder; give a file name (in it, or elsewhere)");
  check_output_folder_can_be_made(folder_of(file), std::string(what) + " " + file.string());
}

void check_output_folder_can_be_made(const std::filesystem::path& folder_path,
                                     std::string_view what) {
  // The nearest folder that exists must be writable; the parts below it are made later.
  std::error_code error;
  std::filesystem::path folder = folder_path;
  while (!std::filesystem::exists(folder, error) && folder.has_parent_path() &&
         folder.parent_path() != folder)
    folder = folder.parent_path();
  if (!std::filesystem::exists(folder, error) && folder.is_relative()) folder = ".";
  if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
    throw InputError(std::string(what) + ": output folder " + in_quotes(folder_path) +
                     " cannot be created: " + in_quotes(folder) +
                     " is a file, not a folder; choose another output path");
  if (std::filesystem::exists(folder, error)) check_output_folder(folder);
}

OutputSet::~OutputSet() {
  for (const auto& [temporary, target] : files_) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  }
}

std::filesystem::path OutputSet::staged(const std::filesystem::path& target) {
  prepare_output_folder(folder_of(target));
  // The target's extension kept last: writers choose a format by it (a .png or .svg plot).
  std::filesystem::path temporary = temporary_path_for(target);
  temporary += target.extension();
  files_.emplace_back(std::move(temporary), target);
  return files_.back().first;
}

void OutputSet::commit() {
  for (const auto& [temporary, target] : files_) {
    std::error_code error;
    std::filesystem::rename(temporary, target, error);
    if (error)
      throw EnvironmentError("cannot move " + temporary.string() + " onto " + target.string() +
                             ": " + error.message());
  }
  files_.clear();
}

}  // namespace papilio::io
