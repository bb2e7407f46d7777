#include "io/scene/scene_keys.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "physics/wing_shape.h"

namespace papilio::io {
namespace {

using physics::deg_to_rad;

std::optional<double> number_of(const toml::node& n) {
  if (auto v = n.value_exact<double>()) return *v;
  if (auto v = n.value_exact<int64_t>()) return static_cast<double>(*v);
  return std::nullopt;
}

// A finite number key with an allowed range; stored as given (key names carry the units).
SceneKey number_key(std::string name, std::string allowed, std::function<bool(double)> ok,
                    std::function<void(SceneConfig&, double)> set) {
  return {std::move(name), std::move(allowed), [ok, set](const toml::node& n, SceneConfig& c) {
            const auto v = number_of(n);
            if (!v || !std::isfinite(*v) || !ok(*v)) return false;
            set(c, *v);
            return true;
          }};
}

bool positive(double v) { return v > 0; }
bool any_finite(double) { return true; }

SceneKey int_key(std::string name, int lo, int hi, std::function<void(SceneConfig&, int)> set) {
  std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {std::move(name), std::move(allowed), [lo, hi, set](const toml::node& n, SceneConfig& c) {
            const auto v = n.value_exact<int64_t>();
            if (!v || *v < lo || *v > hi) return false;
            set(c, static_cast<int>(*v));
            return true;
          }};
}

SceneKey bool_key(std::string name, std::function<void(SceneConfig&, bool)> set) {
  return {std::move(name), "true or false", [set](const toml::node& n, SceneConfig& c) {
            const auto v = n.value_exact<bool>();
            if (!v) return false;
            set(c, *v);
            return true;
          }};
}

SceneKey string_key(std::string name, std::string allowed,
                    std::function<bool(SceneConfig&, const std::string&)> set) {
  return {std::move(name), std::move(allowed), [set](const toml::node& n, SceneConfig& c) {
            const auto v = n.value_exact<std::string>();
            return v && set(c, *v);
          }};
}

// Positions and offsets in metres: |x|, |y|, |z| <= 1e5 keeps them exact in
// the renderer's float (and inside its far plane's reach).
constexpr double kMaxCoordinateM = 1e5;

SceneKey vec3_key(std::string name, std::string allowed, std::function<bool(glm::dvec3)> ok,
                  std::function<void(SceneConfig&, glm::dvec3)> set) {
  return {std::move(name), std::move(allowed), [ok, set](const toml::node& n, SceneConfig& c) {
            const toml::array* a = n.as_array();
            if (!a || a->size() != 3) return false;
            glm::dvec3 v;
            for (int i = 0; i < 3; ++i) {
              const auto x = number_of(*a->get(static_cast<std::size_t>(i)));
              if (!x || !std::isfinite(*x) || std::abs(*x) > kMaxCoordinateM) return false;
              v[i] = *x;
            }
            if (!ok(v)) return false;
            set(c, v);
            return true;
          }};
}

void add_presentation_keys(std::vector<SceneKey>& k) {
  const std::string pos = "a finite number > 0";
  // [render]
  k.push_back(
      int_key("render.width_px", 1, 16384, [](SceneConfig& c, int v) { c.render.width_px = v; }));
  k.push_back(
      int_key("render.height_px", 1, 16384, [](SceneConfig& c, int v) { c.render.height_px = v; }));
  k.push_back(number_key(
      "render.fps", "a number in [0.001, 10000]", [](double v) { return v >= 0.001 && v <= 10000; },
      [](SceneConfig& c, double v) { c.render.fps = v; }));
  k.push_back(int_key("render.msaa", 0, 32, [](SceneConfig& c, int v) { c.render.msaa = v; }));
  // H.264's scale is 0..51, VP9's 0..63; the video writer checks the codec's own.
  k.push_back(int_key("render.video_crf", 0, 63, [](SceneConfig& c, int v) {
    c.render.video_crf = v;
    c.render.video_crf_given = true;
  }));
  k.push_back(number_key(
      "render.time_scale", "a number in [0.001, 1000]",
      [](double v) { return v >= 0.001 && v <= 1000; },
      [](SceneConfig& c, double v) { c.render.time_scale = v; }));
  k.push_back(
      bool_key("render.transparent", [](SceneConfig& c, bool v) { c.render.transparent = v; }));
  k.push_back(int_key("render.motion_blur_samples", 0, 64,
                      [](SceneConfig& c, int v) { c.render.motion_blur_samples = v; }));
  k.push_back(number_key(
      "render.shutter_fraction", "a number in (0, 1]", [](double v) { return v > 0 && v <= 1; },
      [](SceneConfig& c, double v) { c.render.shutter_fraction = v; }));
  k.push_back(number_key(
      "render.pitch_smoothing_s", "a number >= 0 (0: sharp, as the physics)",
      [](double v) { return v >= 0; },
      [](SceneConfig& c, double v) { c.render.pitch_smoothing_s = v; }));
  k.push_back(string_key("render.output",
                         "an output path pattern, e.g. \"renders/x/frame_####.png\"",
                         [](SceneConfig& c, const std::string& v) {
                           c.render.output = v;
                           return !v.empty();
                         }));
  // [camera]
  k.push_back(string_key("camera.mode",
                         "one of \"follow\", \"side\", \"fixed\", \"static\", \"orbit\", \"file\"",
                         [](SceneConfig& c, const std::string& v) {
                           const auto m = scene::parse_camera_mode(v);
                           if (m) c.frame.camera.mode = *m;
                           return m.has_value();
                         }));
  k.push_back(number_key(
      "camera.vertical_fov_deg", "a number in (0, 179]", [](double v) { return v > 0 && v <= 179; },
      [](SceneConfig& c, double v) { c.frame.camera.vertical_fov_deg = v; }));
  // lookAt needs the camera off the vertical through its target.
  k.push_back(vec3_key(
      "camera.follow_offset_m",
      "an array [x, y, z] of numbers within +-1e5 m, at least 1 mm off the vertical",
      [](glm::dvec3 v) { return std::hypot(v.x, v.z) >= 1e-3; },
      [](SceneConfig& c, glm::dvec3 v) { c.frame.camera.follow_offset_m = v; }));
  k.push_back(number_key(
      "camera.follow_lag_s", "a number >= 0", [](double v) { return v >= 0; },
      [](SceneConfig& c, double v) { c.frame.camera.follow_lag_s = v; }));
  k.push_back(number_key(
      "camera.side_distance_m", "a number in (0, 1e4]", [](double v) { return v > 0 && v <= 1e4; },
      [](SceneConfig& c, double v) { c.frame.camera.side_distance_m = v; }));
  k.push_back(number_key(
      "camera.follow_screen_fraction",
      "a number in [0, 1] (the wingspan's share of the frame width; 0: follow_offset_m's length)",
      [](double v) { return v >= 0 && v <= 1; },
      [](SceneConfig& c, double v) { c.frame.camera.follow_screen_fraction = v; }));
  k.push_back(number_key(
      "camera.side_elevation_deg", "a number in [-80, 80]",
      [](double v) { return v >= -80 && v <= 80; },
      [](SceneConfig& c, double v) { c.frame.camera.side_elevation_deg = v; }));
  k.push_back(number_key(
      "camera.side_azimuth_deg", "a number in [-80, 80] (positive: ahead)",
      [](double v) { return v >= -80 && v <= 80; },
      [](SceneConfig& c, double v) { c.frame.camera.side_azimuth_deg = v; }));
  k.push_back(number_key(
      "camera.hold_screen_fraction",
      "a number in [0, 1] (fixed: zoom to hold the wingspan's share of the frame width; 0: off)",
      [](double v) { return v >= 0 && v <= 1; },
      [](SceneConfig& c, double v) { c.frame.camera.hold_screen_fraction = v; }));
  k.push_back(vec3_key(
      "camera.static_target_m", "an array [x, y, z] of numbers within +-1e5 m",
      [](glm::dvec3) { return true; },
      [](SceneConfig& c, glm::dvec3 v) { c.frame.camera.static_target_m = v; }));
  k.push_back(number_key(
      "camera.f_stop", "0 (no depth of field) or an f-number in [0.5, 64]",
      [](double v) { return v == 0 || (v >= 0.5 && v <= 64); },
      [](SceneConfig& c, double v) { c.frame.camera.lens.f_stop = v; }));
  k.push_back(number_key(
      "camera.sensor_height_mm", "a number in [1, 100] (24: full frame)",
      [](double v) { return v >= 1 && v <= 100; },
      [](SceneConfig& c, double v) { c.frame.camera.lens.sensor_height_mm = v; }));
  k.push_back(int_key("camera.dof_samples", 2, 64,
                      [](SceneConfig& c, int v) { c.frame.camera.dof_samples = v; }));
  // A DCC file's camera: setting the file selects camera.mode "file".
  k.push_back(string_key("camera.file",
                         "a path to a .glb or .gltf with an animated camera (at most 4096 bytes)",
                         [](SceneConfig& c, const std::string& v) {
                           c.camera_file = v;
                           c.frame.camera.mode = scene::CameraMode::file;
                           return !v.empty() && v.size() <= 4096;
                         }));
  k.push_back(string_key("camera.node", "the camera node's name (at most 1024 bytes)",
                         [](SceneConfig& c, const std::string& v) {
                           c.camera_node = v;
                           return !v.empty() && v.size() <= 1024;
                         }));
  k.push_back(number_key(
      "camera.orbit_radius_m", "a number in (0, 1e4]", [](double v) { return v > 0 && v <= 1e4; },
      [](SceneConfig& c, double v) { c.frame.camera.orbit_radius_m = v; }));
  k.push_back(number_key(
      "camera.orbit_period_s", "a number in [0.01, 1e6]",
      [](double v) { return v >= 0.01 && v <= 1e6; },
      [](SceneConfig& c, double v) { c.frame.camera.orbit_period_s = v; }));
  k.push_back(number_key(
      "camera.orbit_elevation_deg", "a number in [-80, 80]",
      [](double v) { return v >= -80 && v <= 80; },
      [](SceneConfig& c, double v) { c.frame.camera.orbit_elevation_deg = v; }));
  k.push_back(vec3_key(
      "camera.fixed_position_m", "an array [x, y, z] of numbers within +-1e5 m",
      [](glm::dvec3) { return true; },
      [](SceneConfig& c, glm::dvec3 v) { c.frame.camera.fixed_position_m = v; }));
  k.push_back(bool_key("camera.trail", [](SceneConfig& c, bool v) { c.trail = v; }));
  k.push_back(number_key(
      "camera.trail_length_s", "a number in (0, 1e4]", [](double v) { return v > 0 && v <= 1e4; },
      [](SceneConfig& c, double v) { c.frame.trail_length_s = v; }));
  // [environment]
  k.push_back(number_key(
      "environment.ground_height_m", "a number in [-1e4, 1e4] (metres)",
      [](double v) { return std::abs(v) <= 1e4; },
      [](SceneConfig& c, double v) {
        c.frame.environment.ground_height_m = static_cast<float>(v);
      }));
  k.push_back(number_key(
      "environment.ground_tile_m", "a number in [0.001, 1e4]",
      [](double v) { return v >= 1e-3 && v <= 1e4; },
      [](SceneConfig& c, double v) { c.frame.environment.ground_tile_m = static_cast<float>(v); }));
  k.push_back({"render.passes",
               "a list of 1 to 5 distinct names from \"beauty\", \"depth\", \"motion\", "
               "\"vector\", \"cryptomatte\"",
               [](const toml::node& n, SceneConfig& c) {
                 const toml::array* a = n.as_array();
                 if (!a || a->empty() || a->size() > 5) return false;
                 RenderPasses p;
                 p.beauty = false;
                 p.given = true;
                 for (const toml::node& item : *a) {
                   const auto name = item.value_exact<std::string>();
                   if (!name) return false;
                   bool* flag = *name == "beauty"        ? &p.beauty
                                : *name == "depth"       ? &p.depth
                                : *name == "motion"      ? &p.motion
                                : *name == "vector"      ? &p.vector
                                : *name == "cryptomatte" ? &p.cryptomatte
                                                         : nullptr;
                   if (flag == nullptr || *flag) return false;  // unknown, or twice
                   *flag = true;
                 }
                 c.render.passes = p;
                 return true;
               }});
  k.push_back(string_key("render.exr_compression",
                         "\"zip\" (lossless) or \"dwaa\" (lossy beauty, lossless data)",
                         [](SceneConfig& c, const std::string& v) {
                           c.render.exr_dwaa = v == "dwaa";
                           c.render.exr_compression_given = true;
                           return v == "zip" || v == "dwaa";
                         }));
  k.push_back(string_key("render.tone_curve",
                         "\"filmic\" (an ACES fit) or \"none\" (scene-linear, clipped at 1)",
                         [](SceneConfig& c, const std::string& v) {
                           c.frame.environment.filmic = v == "filmic";
                           return v == "filmic" || v == "none";
                         }));
  k.push_back(number_key(
      "render.exposure_ev", "a number in [-10, 10] (stops before the filmic tone curve)",
      [](double v) { return v >= -10 && v <= 10; },
      [](SceneConfig& c, double v) { c.frame.environment.exposure_ev = static_cast<float>(v); }));
  k.push_back(string_key("environment.style",
                         "one of \"meadow\", \"studio\", \"checker\", \"none\" (the sky alone, "
                         "for a set with its own ground)",
                         [](SceneConfig& c, const std::string& v) {
                           using scene::EnvironmentStyle;
                           if (v == "meadow")
                             c.frame.environment.style = EnvironmentStyle::meadow;
                           else if (v == "studio")
                             c.frame.environment.style = EnvironmentStyle::studio;
                           else if (v == "checker")
                             c.frame.environment.style = EnvironmentStyle::checker;
                           else if (v == "none")
                             c.frame.environment.style = EnvironmentStyle::none;
                           else
                             return false;
                           return true;
                         }));
  k.push_back(int_key("environment.seed", 0, 1000000000, [](SceneConfig& c, int v) {
    c.frame.environment.seed = static_cast<std::uint32_t>(v);
  }));
  k.push_back(bool_key("environment.shadows",
                       [](SceneConfig& c, bool v) { c.frame.environment.shadows = v; }));
  k.push_back(vec3_key(
      "environment.sun_direction", "an array [x, y, z] within +-1e5, not all 0 (towards the sun)",
      [](glm::dvec3 v) { return glm::length(v) > 1e-9; },
      [](SceneConfig& c, glm::dvec3 v) { c.frame.sun.direction_to_sun = glm::vec3(v); }));
  k.push_back(number_key(
      "environment.sun_intensity", "a number in [0, 1000]",
      [](double v) { return v >= 0 && v <= 1000; },
      [](SceneConfig& c, double v) { c.frame.sun.intensity = static_cast<float>(v); }));
  // [model]
  auto model_name = [&k](std::string key, std::string ModelConfig::*field) {
    k.push_back(string_key(std::move(key), "a non-empty string",
                           [field](SceneConfig& c, const std::string& v) {
                             c.model.*field = v;
                             return !v.empty();
                           }));
  };
  model_name("model.file", &ModelConfig::file);
  model_name("model.body_node", &ModelConfig::body_node);
  model_name("model.left_wing_node", &ModelConfig::left_wing_node);
  model_name("model.right_wing_node", &ModelConfig::right_wing_node);
}

// Wind speeds: a butterfly flies at 3-4 m/s; 100 m/s is beyond any air it
// could be in, and keeps every product in eq. 7 and 10 far from overflow.
constexpr double kMaxWindM_S = 100.0;
constexpr std::size_t kMaxGusts = 1000;

std::optional<physics::AirVelocity> wind_vector(const toml::node& n) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) return std::nullopt;
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const auto x = number_of(*a->get(static_cast<std::size_t>(i)));
    if (!x || !std::isfinite(*x) || std::abs(*x) > kMaxWindM_S) return std::nullopt;
    v[i] = *x;
  }
  return physics::AirVelocity{v[0], v[1], v[2]};
}

std::optional<double> number_in(const toml::table& t, const char* key, double lo, double hi) {
  const toml::node* n = t.get(key);
  const auto v = n ? number_of(*n) : std::nullopt;
  if (!v || !std::isfinite(*v) || *v < lo || *v > hi) return std::nullopt;
  return v;
}

// A [lo, hi] pair within [min, max] (lo <= hi).
std::optional<std::pair<double, double>> range_of(const toml::node& n, double min, double max) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2) return std::nullopt;
  const auto lo = number_of(*a->get(0)), hi = number_of(*a->get(1));
  if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi) || *lo < min || *hi > max ||
      *lo > *hi)
    return std::nullopt;
  return std::pair{*lo, *hi};
}

SceneKey range_key(std::string name, std::string allowed, double min, double max,
                   std::function<void(SceneConfig&, double, double)> set) {
  return {std::move(name), std::move(allowed),
          [min, max, set](const toml::node& n, SceneConfig& c) {
            const auto r = range_of(n, min, max);
            if (!r) return false;
            set(c, r->first, r->second);
            return true;
          }};
}

// Group flight (physics/flock.h).
void add_flock_keys(std::vector<SceneKey>& k) {
  k.push_back(int_key("flock.count", 0, physics::kMaxFlockCount,
                      [](SceneConfig& c, int v) { c.flock.count = v; }));
  k.push_back(int_key("flock.seed", 0, 2147483647,
                      [](SceneConfig& c, int v) { c.flock.seed = static_cast<std::uint64_t>(v); }));
  k.push_back(range_key("flock.size_range", "[lo, hi] with 0.2 <= lo <= hi <= 5 (scale factors)",
                        0.2, 5.0, [](SceneConfig& c, double lo, double hi) {
                          c.flock.size_min = lo;
                          c.flock.size_max = hi;
                        }));
  k.push_back(range_key("flock.frequency_range_hz", "[lo, hi] with 0.1 <= lo <= hi <= 1000 (Hz)",
                        0.1, 1000.0, [](SceneConfig& c, double lo, double hi) {
                          c.flock.frequency_min_hz = lo;
                          c.flock.frequency_max_hz = hi;
                        }));
  k.push_back(range_key("flock.phase_range", "[lo, hi] with 0 <= lo <= hi <= 1 (stroke periods)",
                        0.0, 1.0, [](SceneConfig& c, double lo, double hi) {
                          c.flock.phase_min = lo;
                          c.flock.phase_max = hi;
                        }));
  k.push_back(vec3_key(
      "flock.scatter_m", "an array [x, y, z] of numbers in [0, 1e4] (m)",
      [](glm::dvec3 v) {
        return v.x >= 0 && v.y >= 0 && v.z >= 0 && v.x <= 1e4 && v.y <= 1e4 && v.z <= 1e4;
      },
      [](SceneConfig& c, glm::dvec3 v) {
        c.flock.scatter_x_m = v.x;
        c.flock.scatter_y_m = v.y;
        c.flock.scatter_z_m = v.z;
      }));
  k.push_back(number_key(
      "flock.separation_m", "a number in [0, 100] (m; 0: members may pass through each other)",
      [](double v) { return v >= 0 && v <= 100; },
      [](SceneConfig& c, double v) { c.flock.separation_m = v; }));
  k.push_back(number_key(
      "flock.tint_variation", "a number in [0, 0.5] (0: every member alike)",
      [](double v) { return v >= 0 && v <= 0.5; },
      [](SceneConfig& c, double v) { c.flock_tint_variation = v; }));
}

// The air's motion (MODEL.md §8 "Wind", physics/wind.h).
void add_wind_keys(std::vector<SceneKey>& k) {
  k.push_back({"air.wind_m_s", "an array [x, y, z] of numbers within +-100 m/s",
               [](const toml::node& n, SceneConfig& c) {
                 const auto v = wind_vector(n);
                 if (!v) return false;
                 c.flight.air.wind.constant = *v;
                 return true;
               }});
  k.push_back(string_key("air.wind_file",
                         "a CSV file path (columns t,x,y,z: seconds and m/s; docs/wind.md)",
                         [](SceneConfig& c, const std::string& v) {
                           if (v.empty()) return false;
                           c.wind_file = v;
                           return true;
                         }));
  k.push_back({"air.gusts",
               "an array of at most 1000 tables {start_s = [0, 1e5], duration_s = (0, 1e4], "
               "peak_m_s = [x, y, z] within +-100 m/s} and nothing else",
               [](const toml::node& n, SceneConfig& c) {
                 const toml::array* a = n.as_array();
                 if (!a || a->size() > kMaxGusts) return false;
                 std::vector<physics::Gust> gusts;
                 for (const toml::node& item : *a) {
                   const toml::table* t = item.as_table();
                   if (!t || t->size() != 3) return false;
                   const auto start = number_in(*t, "start_s", 0.0, 1e5);
                   const auto duration = number_in(*t, "duration_s", 0.0, 1e4);
                   const toml::node* peak_node = t->get("peak_m_s");
                   const auto peak = peak_node ? wind_vector(*peak_node) : std::nullopt;
                   if (!start || !duration || *duration <= 0.0 || !peak) return false;
                   gusts.push_back({*start, *duration, *peak});
                 }
                 c.flight.air.wind.gusts = std::move(gusts);
                 return true;
               }});
  auto turbulence = [](SceneConfig& c, auto change) {
    physics::WindField& w = c.flight.air.wind;
    change(w.turbulence_params);
    w.turbulence = physics::make_turbulence(w.turbulence_params);
  };
  k.push_back(number_key(
      "air.turbulence_m_s", "a number in [0, 20] (m/s, RMS per axis)",
      [](double v) { return v >= 0 && v <= 20; },
      [turbulence](SceneConfig& c, double v) {
        turbulence(c, [v](physics::TurbulenceParams& p) { p.intensity_m_s = v; });
      }));
  k.push_back(number_key(
      "air.turbulence_scale_m", "a number in [0.001, 1e4] (m)",
      [](double v) { return v >= 1e-3 && v <= 1e4; },
      [turbulence](SceneConfig& c, double v) {
        turbulence(c, [v](physics::TurbulenceParams& p) { p.length_scale_m = v; });
      }));
  k.push_back(int_key("air.turbulence_seed", 0, 2147483647, [turbulence](SceneConfig& c, int v) {
    turbulence(c, [v](physics::TurbulenceParams& p) { p.seed = static_cast<std::uint64_t>(v); });
  }));
}

// [set] (docs/set.md).
constexpr std::size_t kMaxSetNodes = 4096;

void add_set_keys(std::vector<SceneKey>& k) {
  k.push_back(string_key("set.file",
                         "a non-empty path: a .glb or .gltf (or another format the [model] "
                         "reader takes), relative to the scene file",
                         [](SceneConfig& c, const std::string& v) {
                           c.set.file = v;
                           return !v.empty();
                         }));
  k.push_back({"set.nodes", "a list of 1 to 4096 distinct non-empty node names",
               [](const toml::node& n, SceneConfig& c) {
                 const toml::array* a = n.as_array();
                 if (!a || a->empty() || a->size() > kMaxSetNodes) return false;
                 std::vector<std::string> names;
                 for (const toml::node& item : *a) {
                   const auto name = item.value_exact<std::string>();
                   if (!name || name->empty()) return false;
                   if (std::find(names.begin(), names.end(), *name) != names.end()) return false;
                   names.push_back(*name);
                 }
                 c.set.nodes = std::move(names);
                 return true;
               }});
  k.push_back(vec3_key(
      "set.offset_m", "an array [x, y, z] of numbers within +-1e5 m",
      [](glm::dvec3) { return true; }, [](SceneConfig& c, glm::dvec3 v) { c.set.offset_m = v; }));
  k.push_back(number_key(
      "set.yaw_deg", "a number in [-360, 360] (degrees about +y)",
      [](double v) { return std::abs(v) <= 360; },
      [](SceneConfig& c, double v) { c.set.yaw_deg = v; }));
  k.push_back(number_key(
      "set.scale", "a number in [1e-4, 1e4]", [](double v) { return v >= 1e-4 && v <= 1e4; },
      [](SceneConfig& c, double v) { c.set.scale = v; }));
}

}  // namespace

const std::vector<SceneKey>& scene_key_table() {
  static const std::vector<SceneKey> table = [] {
    const std::string pos = "a finite number > 0";
    std::vector<SceneKey> k;
    k.push_back(number_key("air.density_kg_m3", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.air.density_kg_m3 = v; }));
    k.push_back(number_key("air.drag_coefficient", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.air.drag_coefficient = v; }));
    k.push_back(number_key("air.gravity_m_s2",
                           "a finite number (0 gives the paper's printed eq. 11)", any_finite,
                           [](SceneConfig& c, double v) { c.flight.air.gravity_m_s2 = v; }));
    add_wind_keys(k);
    add_flock_keys(k);
    k.push_back(number_key("butterfly.mass_kg", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.butterfly.mass_kg = v; }));
    k.push_back(number_key("butterfly.wing_length_m", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.butterfly.wing_length_m = v; }));
    k.push_back(number_key("butterfly.wing_width_m", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.butterfly.wing_width_m = v; }));
    k.push_back({"butterfly.wing_shape",
                 "one of \"narrowing\", \"widening\", \"rectangle\", \"mesh\" (the model's own "
                 "wings)",
                 [](const toml::node& n, SceneConfig& c) {
                   const auto s = n.value_exact<std::string>();
                   const auto shape = s ? physics::parse_wing_shape(*s) : std::nullopt;
                   if (!shape) return false;
                   c.flight.butterfly.wing_shape = *shape;
                   return true;
                 }});
    k.push_back(number_key("butterfly.body_area_m2", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.butterfly.body_area_m2 = v; }));
    k.push_back(number_key("stroke.frequency_hz", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.stroke.frequency_hz = v; }));
    k.push_back(number_key(
        "stroke.amplitude_deg", "a number in (0, 90]", [](double v) { return v > 0 && v <= 90; },
        [](SceneConfig& c, double v) { c.flight.stroke.amplitude_rad = deg_to_rad(v); }));
    k.push_back(number_key(
        "stroke.phi_up_deg", "a number in [-90, 90]", [](double v) { return std::abs(v) <= 90; },
        [](SceneConfig& c, double v) { c.flight.stroke.phi_up_rad = deg_to_rad(v); }));
    k.push_back(number_key(
        "stroke.phi_down_deg", "a number in [-90, 90]", [](double v) { return std::abs(v) <= 90; },
        [](SceneConfig& c, double v) { c.flight.stroke.phi_down_rad = deg_to_rad(v); }));
    k.push_back(number_key("simulation.duration_s", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.simulation.duration_s = v; }));
    k.push_back(number_key("simulation.time_step_s", pos, positive,
                           [](SceneConfig& c, double v) { c.flight.simulation.time_step_s = v; }));
    add_presentation_keys(k);
    add_set_keys(k);
    return k;
  }();
  return table;
}

}  // namespace papilio::io
