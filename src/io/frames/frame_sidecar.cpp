#include "io/frames/frame_sidecar.h"

#include <cmath>

#include "io/file/atomic_file.h"

namespace papilio::io {
namespace {

// Column-major 4x4 as rows, so the JSON reads like the matrix on paper.
nlohmann::ordered_json matrix_rows(const glm::mat4& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}

nlohmann::ordered_json conventions() {
  return {{"units", "metres, seconds, radians unless a key says _deg"},
          {"world_axes", "x to the butterfly's left, y up, z forward (glTF: +Y up, +Z front)"},
          {"matrices", "4x4, listed as rows; transform column vectors: p_world = M * p_local"},
          {"camera_frame", "OpenGL: the camera looks down its -Z, +Y up, +X right"},
          {"pixel_frame",
           "origin at the top-left corner of the image, x right, y down; "
           "pixel (i, j) covers [i, i+1) x [j, j+1)"},
          {"intrinsics",
           "pinhole: u = cx + fx * X / -Z, v = cy - fy * Y / -Z for camera-frame (X, Y, Z)"}};
}

nlohmann::ordered_json physics_json(const anim::Pose& pose) {
  const auto& x = pose.state;
  const auto& f = pose.forces;
  return {{"t_s", pose.t_s},
          {"y_m", x.y_m},
          {"z_m", x.z_m},
          {"vy_m_s", x.vy_m_s},
          {"vz_m_s", x.vz_m_s},
          {"theta_rad", f.stroke.theta_rad},
          {"omega_rad_s", f.stroke.omega_rad_s},
          {"phi_rad", f.stroke.phi_rad},
          {"fy_n", f.fy_n},
          {"fz_n", f.fz_n},
          {"rendered_pitch_rad", pose.body_pitch_rad}};
}

}  // namespace

std::filesystem::path sidecar_path_for(const std::filesystem::path& image_path) {
  std::filesystem::path p = image_path;
  p.replace_extension(".json");
  return p;
}

nlohmann::ordered_json sidecar_json(const FrameSidecar& s) {
  const double fy = 0.5 * s.height_px / std::tan(0.5 * s.camera.vertical_fov_rad);
  const double aspect = static_cast<double>(s.width_px) / s.height_px;
  nlohmann::ordered_json j;
  j["conventions"] = conventions();
  j["frame"] = s.frame;
  j["image"] = s.image;
  j["time_s"] = s.pose.t_s;
  j["camera"] = {
      {"intrinsics",
       {{"width_px", s.width_px},
        {"height_px", s.height_px},
        {"vertical_fov_deg", glm::degrees(static_cast<double>(s.camera.vertical_fov_rad))},
        {"horizontal_fov_deg",
         glm::degrees(2.0 * std::atan(std::tan(0.5 * s.camera.vertical_fov_rad) * aspect))},
        {"fx_px", fy},
        {"fy_px", fy},
        {"cx_px", 0.5 * s.width_px},
        {"cy_px", 0.5 * s.height_px},
        {"near_m", s.camera.near_m},
        {"far_m", s.camera.far_m},
        {"projection", matrix_rows(s.camera.projection)}}},
      {"extrinsics",
       {{"position_m", {s.camera.position_m.x, s.camera.position_m.y, s.camera.position_m.z}},
        {"world_to_camera", matrix_rows(s.camera.view)},
        {"camera_to_world", matrix_rows(glm::inverse(s.camera.view))}}}};
  if (!s.flock.empty()) {
    j["butterflies"] = nlohmann::ordered_json::array();
    for (const SidecarButterfly& b : s.flock)
      j["butterflies"].push_back({{"name", b.name},
                                  {"scale", b.scale},
                                  {"body_to_world", matrix_rows(b.body_to_world)},
                                  {"left_wing_to_world", matrix_rows(b.left_wing_to_world)},
                                  {"right_wing_to_world", matrix_rows(b.right_wing_to_world)},
                                  {"physics", physics_json(b.pose)}});
    return j;
  }
  j["body_to_world"] = matrix_rows(s.body_to_world);
  j["left_wing_to_world"] = matrix_rows(s.left_wing_to_world);
  j["right_wing_to_world"] = matrix_rows(s.right_wing_to_world);
  j["physics"] = physics_json(s.pose);
  return j;
}

nlohmann::ordered_json clip_sidecar_json(const std::vector<FrameSidecar>& frames, double fps,
                                         double time_scale) {
  nlohmann::ordered_json j;
  j["conventions"] = conventions();
  j["fps"] = fps;
  j["time_scale"] = time_scale;
  j["frames"] = nlohmann::ordered_json::array();
  for (const FrameSidecar& f : frames) {
    nlohmann::ordered_json one = sidecar_json(f);
    one.erase("conventions");
    j["frames"].push_back(std::move(one));
  }
  return j;
}

std::filesystem::path clip_sidecar_path_for(const FramePattern& pattern) {
  std::filesystem::path path = pattern.path_with_frame_text("clip");
  path.replace_extension(".json");
  return path;
}

void write_json_atomically(const std::filesystem::path& path, const nlohmann::ordered_json& json) {
  const std::string text = json.dump(1) + "\n";
  write_file_atomically(path, text);
}

}  // namespace papilio::io
