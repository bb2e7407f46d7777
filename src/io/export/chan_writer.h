#pragma once
// Nuke .chan files: plain text, one line per frame,
//   frame tx ty tz rx ry rz [vfov]
// translations in metres (world axes: x left, y up, z forward; Nuke's +Y up,
// right-handed, cameras looking down -Z, like glTF), rotations in degrees in
// Nuke's default rotation order ZXY for Camera and Axis nodes: the rotation
// matrix is Ry(ry) * Rx(rx) * Rz(rz) (Z applied first). The camera file adds
// the vertical field of view in degrees as the last column.
//
// `papilio export --format chan --out NAME.chan` writes NAME_camera.chan (the
// render camera, world transform = inverse view) and NAME_body.chan (the body
// node's world transform, as the renderer places it). Frame numbers are the
// clip's own (those of `papilio render`).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "io/export/animation_export.h"

namespace papilio::io {

struct ChanRow {
  std::int64_t frame = 0;
  glm::dvec3 translation_m{0.0};
  glm::dvec3 rotation_deg{0.0};  // (rx, ry, rz), order ZXY
  std::optional<double> vertical_fov_deg;
};

// Euler angles (rx, ry, rz) in degrees with R = Ry * Rx * Rz.
glm::dvec3 euler_zxy_deg(const glm::dmat3& rotation);
glm::dmat3 rotation_from_euler_zxy_deg(const glm::dvec3& rotation_deg);

std::string format_chan(const std::vector<ChanRow>& rows);
// Throws InputError naming the line when a line is not 7 (or 8) numbers.
std::vector<ChanRow> parse_chan(std::string_view text);

struct ChanPaths {
  std::filesystem::path camera;
  std::filesystem::path body;                // the one butterfly's (not written for a flock)
  std::vector<std::filesystem::path> flock;  // a flock's: NAME_flock_0007.chan each
};
// NAME.chan (or NAME) -> NAME_camera.chan, NAME_body.chan, and for a flock
// NAME_<member>.chan for each of `in.flock`.
ChanPaths chan_paths_for(const std::filesystem::path& out,
                         const std::vector<ExportedButterfly>& flock = {});

std::vector<ChanRow> camera_chan_rows(const AnimationExportInput& in);
// The one butterfly's body, or flock member `member`'s. A .chan has no
// scale: a member's is in the glTF/FBX export and the render's sidecar.
std::vector<ChanRow> body_chan_rows(const AnimationExportInput& in, int member = -1);

// Writes the camera's and every body's file, each atomically; when one
// cannot be written those already written are removed again. InputError for
// a missing or unwritable folder.
ChanPaths write_chan_files(const AnimationExportInput& in, const std::filesystem::path& out);

}  // namespace papilio::io
