#include "io/export/fbx_export.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "io/file/staging.h"

namespace papilio::io {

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
  const std::vector<std::string> args = {blender->string(),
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
                                         "--body=" + exported_body_name(in),
                                         "--report",
                                         report_file.string()};
  {
    const int status = run_program(args, log, work.path());  // its scratch files in there too
    if (status != 0 || !std::filesystem::is_regular_file(report_file, error)) {
      throw std::runtime_error("Blender could not convert the .glb to FBX (exit " +
                               std::to_string(status) + "); the end of its output:\n" +
                               log_tail(log, 15));
    }
    const nlohmann::json report = nlohmann::json::parse(std::ifstream(report_file));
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
