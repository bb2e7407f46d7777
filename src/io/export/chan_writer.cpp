#include "io/export/chan_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <sstream>
#include <utility>

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/file/atomic_file.h"

namespace papilio::io {
namespace {

glm::dmat3 rot_x(double a) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), a, glm::dvec3(1, 0, 0)));
}
glm::dmat3 rot_y(double a) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), a, glm::dvec3(0, 1, 0)));
}
glm::dmat3 rot_z(double a) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), a, glm::dvec3(0, 0, 1)));
}

ChanRow row_for(std::int64_t frame, const glm::dmat4& world) {
  ChanRow row;
  row.frame = frame;
  row.translation_m = glm::dvec3(world[3]);
  glm::dmat3 r(world);
  for (int c = 0; c < 3; ++c) r[c] = glm::normalize(r[c]);
  row.rotation_deg = euler_zxy_deg(r);
  return row;
}

}  // namespace

glm::dvec3 euler_zxy_deg(const glm::dmat3& m) {
  // R = Ry(a) Rx(b) Rz(c): R[row 1][col 2] = -sin b, R[0][2] = sin a cos b, R[2][2] = cos a cos b,
  // R[1][0] = cos b sin c, R[1][1] = cos b cos c. glm indexes m[col][row].
  const double sb = std::clamp(-m[2][1], -1.0, 1.0);
  const double b = std::asin(sb);
  double a = 0, c = 0;
  if (std::abs(sb) < 1.0 - 1e-12) {
    a = std::atan2(m[2][0], m[2][2]);
    c = std::atan2(m[0][1], m[1][1]);
  } else {  // gimbal lock: put everything in ry
    a = std::atan2(-m[0][2], m[0][0]);
    c = 0;
  }
  return glm::degrees(glm::dvec3(b, a, c));
}

glm::dmat3 rotation_from_euler_zxy_deg(const glm::dvec3& d) {
  const glm::dvec3 r = glm::radians(d);
  return rot_y(r.y) * rot_x(r.x) * rot_z(r.z);
}

std::string format_chan(const std::vector<ChanRow>& rows) {
  std::string out;
  char line[512];
  for (const ChanRow& row : rows) {
    ChanRow r = row;
    r.translation_m += glm::dvec3(0.0);  // -0 prints as 0
    r.rotation_deg += glm::dvec3(0.0);
    int n = std::snprintf(line, sizeof line, "%lld %.9g %.9g %.9g %.9g %.9g %.9g",
                          static_cast<long long>(r.frame), r.translation_m.x, r.translation_m.y,
                          r.translation_m.z, r.rotation_deg.x, r.rotation_deg.y, r.rotation_deg.z);
    out.append(line, static_cast<std::size_t>(n));
    if (r.vertical_fov_deg) {
      n = std::snprintf(line, sizeof line, " %.9g", *r.vertical_fov_deg);
      out.append(line, static_cast<std::size_t>(n));
    }
    out.push_back('\n');
  }
  return out;
}

std::vector<ChanRow> parse_chan(std::string_view text) {
  std::vector<ChanRow> rows;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    std::vector<double> v;
    double x;
    while (fields >> x) v.push_back(x);
    if (!fields.eof() || (v.size() != 7 && v.size() != 8))
      throw InputError(".chan line " + std::to_string(line_number) + " \"" + line +
                       "\": expected frame tx ty tz rx ry rz [vfov] as numbers");
    ChanRow r;
    r.frame = static_cast<std::int64_t>(std::llround(v[0]));
    r.translation_m = {v[1], v[2], v[3]};
    r.rotation_deg = {v[4], v[5], v[6]};
    if (v.size() == 8) r.vertical_fov_deg = v[7];
    rows.push_back(r);
  }
  return rows;
}

ChanPaths chan_paths_for(const std::filesystem::path& out,
                         const std::vector<ExportedButterfly>& flock) {
  std::filesystem::path base = out;
  if (base.extension() == ".chan") base.replace_extension();
  const std::string stem = base.filename().string();
  ChanPaths paths{
      base.parent_path() / (stem + "_camera.chan"), base.parent_path() / (stem + "_body.chan"), {}};
  for (const ExportedButterfly& b : flock)
    paths.flock.push_back(base.parent_path() / (stem + "_" + b.name + ".chan"));
  return paths;
}

std::vector<ChanRow> camera_chan_rows(const AnimationExportInput& in) {
  std::vector<ChanRow> rows;
  for (std::size_t i = 0; i < in.track->poses.size(); ++i) {
    ChanRow r = row_for(in.track->first_frame + static_cast<std::int64_t>(i),
                        camera_world_transform(in, in.track->poses[i]));
    r.vertical_fov_deg = in.camera.vertical_fov_deg;
    rows.push_back(r);
  }
  return rows;
}

std::vector<ChanRow> body_chan_rows(const AnimationExportInput& in, int member) {
  const anim::Track& track =
      member < 0 ? *in.track : *in.flock[static_cast<std::size_t>(member)].track;
  // A butterfly with its own model file: its own body node.
  const scene::ModelBinding& binding =
      member < 0 ? in.binding
                 : in.flock[static_cast<std::size_t>(member)].binding.value_or(in.binding);
  std::vector<ChanRow> rows;
  for (std::size_t i = 0; i < track.poses.size(); ++i)
    rows.push_back(row_for(track.first_frame + static_cast<std::int64_t>(i),
                           body_world_transform(*in.model, binding, track.poses[i])));
  return rows;
}

ChanPaths write_chan_files(const AnimationExportInput& in, const std::filesystem::path& out) {
  const ChanPaths paths = chan_paths_for(out, in.flock);
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  files.emplace_back(paths.camera, format_chan(camera_chan_rows(in)));
  if (in.flock.empty()) files.emplace_back(paths.body, format_chan(body_chan_rows(in)));
  for (std::size_t m = 0; m < in.flock.size(); ++m) {
    throw_if_stop_requested();
    files.emplace_back(paths.flock[m], format_chan(body_chan_rows(in, static_cast<int>(m))));
  }
  std::size_t written = 0;
  try {
    for (const auto& [path, text] : files) {
      throw_if_stop_requested();
      write_file_atomically(path, text);
      ++written;
    }
  } catch (...) {
    std::error_code error;
    for (std::size_t k = 0; k < written; ++k) std::filesystem::remove(files[k].first, error);
    throw;
  }
  return paths;
}

}  // namespace papilio::io
