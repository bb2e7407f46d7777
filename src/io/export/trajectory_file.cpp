#include "io/export/trajectory_file.h"

#include <array>
#include <charconv>
#include <span>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/file/atomic_file.h"
#include "io/file/file_names.h"
#include "io/file/number_text.h"
#include "io/file/output_format.h"

namespace papilio::io {
namespace {

// The planar columns of DESIGN.md first, then the 3D extension's (MODEL.md §8).
constexpr std::array<const char*, 15> kColumns = {"t",     "y",     "z",       "vy",   "vz",
                                                  "theta", "omega", "phi",     "fy",   "fz",
                                                  "x",     "vx",    "heading", "bank", "fx"};

std::array<double, 15> row_of(const physics::TrajectorySample& s) {
  return {s.t_s,
          s.state.y_m,
          s.state.z_m,
          s.state.vy_m_s,
          s.state.vz_m_s,
          s.forces.stroke.theta_rad,
          s.forces.stroke.omega_rad_s,
          s.forces.stroke.phi_rad,
          s.forces.fy_n,
          s.forces.fz_n,
          s.state.x_m,
          s.state.vx_m_s,
          s.state.heading_rad,
          s.forces.stroke.bank_rad,
          s.forces.fx_n};
}

}  // namespace

void check_trajectory_samples(std::int64_t steps, std::int64_t stride, const std::string& option) {
  const double samples = static_cast<double>(steps) / static_cast<double>(stride);
  if (samples > kMaxTrajectorySamples)
    throw InputError(option + " would hold " + std::to_string(static_cast<std::int64_t>(samples)) +
                     " samples; at most " +
                     std::to_string(static_cast<std::int64_t>(kMaxTrajectorySamples)) +
                     ": write every Nth step with --stride N");
}

TrajectoryFormat trajectory_format_for(const std::filesystem::path& path) {
  return output_format_for(path, kTrajectory, "trajectory file") == OutputFormat::json
             ? TrajectoryFormat::json
             : TrajectoryFormat::csv;
}

std::string trajectory_csv(const std::vector<physics::TrajectorySample>& samples) {
  std::string out;
  out.reserve(samples.size() * 160 + 64);
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    if (c) out += ',';
    out += kColumns[c];
  }
  out += '\n';
  for (std::size_t n = 0; const auto& s : samples) {
    if ((n++ & 0xFFFF) == 0) throw_if_stop_requested();
    const auto row = row_of(s);
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      append_number(out, row[c]);
    }
    out += '\n';
  }
  return out;
}

std::string trajectory_json(const std::vector<physics::TrajectorySample>& samples) {
  // Column arrays keep the file compact and load straight into numpy/pandas.
  nlohmann::ordered_json j;
  j["units"] = {{"t", "s"},         {"y", "m"},       {"z", "m"},         {"vy", "m/s"},
                {"vz", "m/s"},      {"theta", "rad"}, {"omega", "rad/s"}, {"phi", "rad"},
                {"fy", "N"},        {"fz", "N"},      {"x", "m"},         {"vx", "m/s"},
                {"heading", "rad"}, {"bank", "rad"},  {"fx", "N"}};
  for (const char* c : kColumns) j["columns"][c] = nlohmann::json::array();
  for (std::size_t n = 0; const auto& s : samples) {
    if ((n++ & 0xFFFF) == 0) throw_if_stop_requested();
    const auto row = row_of(s);
    for (std::size_t c = 0; c < row.size(); ++c) j["columns"][kColumns[c]].push_back(row[c]);
  }
  return j.dump() + "\n";
}

void write_trajectory(const std::filesystem::path& path,
                      const std::vector<physics::TrajectorySample>& samples) {
  const std::string text = trajectory_format_for(path) == TrajectoryFormat::csv
                               ? trajectory_csv(samples)
                               : trajectory_json(samples);
  write_file_atomically(path, text);
}

}  // namespace papilio::io
