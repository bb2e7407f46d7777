#include "io/export/fbx_export.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "io/file/staging.h"

extern char** environ;

namespace papilio::io {
namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tail(const std::string& text, std::size_t lines) {
  std::size_t at = text.size();
  for (std::size_t n = 0; n <= lines && at > 0; ++n) {
    at = text.rfind('\n', at - 1);
    if (at == std::string::npos) return text;
  }
  return text.substr(at + 1);
}

// Runs argv with stdout and stderr into `log`; returns the exit status (-1: killed).
int run_program(const std::vector<std::string>& args, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(spawned));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw std::runtime_error("waiting for " + args[0] + ": " + std::strerror(errno));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::optional<std::filesystem::path> find_program_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream folders(path);
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(folder) / name;
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return std::nullopt;
}

FbxReport write_fbx(const AnimationExportInput& in, const std::filesystem::path& path,
                    const std::filesystem::path& conversion_script) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code error;
  const std::optional<std::filesystem::path> blender = find_program_on_path("blender");
  if (!blender)
    throw InputError(
        "FBX export needs Blender (its FBX exporter writes the file), and `blender` is not on "
        "PATH; "
        "install Debian's package: apt-get install blender (or export --format glb and convert it "
        "yourself)");
  if (!std::filesystem::is_regular_file(conversion_script, error))
    throw std::runtime_error("the Blender conversion script " + conversion_script.string() +
                             " is missing");

  // Everything Blender reads and writes stays in one staging folder beside the
  // target; the FBX is renamed out of it only once the re-import checked it.
  const StagingFolder work(path);
  const std::filesystem::path glb = work.path() / "flight.glb";
  write_animated_gltf(in, glb, GltfFormat::glb, OutputFolder::private_staging);
  const std::filesystem::path report_file = work.path() / "report.json";
  const std::filesystem::path log = work.path() / "blender.log";
  const std::filesystem::path staged = work.path() / "flight.fbx";
  const anim::Track& track = *in.track;
  const std::int64_t first = track.first_frame;
  const std::int64_t last = track.first_frame + static_cast<std::int64_t>(track.poses.size()) - 1;
  const std::vector<std::string> args = {
      blender->string(),
      "-b",
      "--factory-startup",
      "--python-exit-code",
      "1",
      "--python",
      conversion_script.string(),
      "--",
      glb.string(),
      staged.string(),
      "--fps",
      std::to_string(track.fps),
      "--frame-start",
      std::to_string(first),
      "--frame-end",
      std::to_string(last),
      "--body",
      in.model->nodes[static_cast<std::size_t>(in.binding.body)].name,
      "--report",
      report_file.string()};
  {
    const int status = run_program(args, log);
    if (status != 0 || !std::filesystem::is_regular_file(report_file, error)) {
      throw std::runtime_error("Blender could not convert the .glb to FBX (exit " +
                               std::to_string(status) + "); the end of its output:\n" +
                               tail(read_text(log), 15));
    }
    const nlohmann::json report = nlohmann::json::parse(read_text(report_file));
    FbxReport result;
    result.frames_expected = track.poses.size();
    result.body_keys = report.at("body_keys").get<std::size_t>();
    if (!report.value("ok", false) || result.body_keys != result.frames_expected) {
      throw std::runtime_error("the FBX Blender wrote lost keys: re-imported, the body has " +
                               std::to_string(result.body_keys) + " keys of " +
                               std::to_string(result.frames_expected) + " (" + report.dump() + ")");
    }
    std::filesystem::rename(staged, path);
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
}

}  // namespace papilio::io
