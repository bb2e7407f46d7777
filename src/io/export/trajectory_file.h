#pragma once
// Trajectory files of `papilio simulate --out` (DESIGN.md): CSV or JSON by extension.
// Columns: t,y,z,vy,vz,theta,omega,phi,fy,fz,x,vx,heading,bank,fx (SI; fx, fy, fz
// are eq. 11's wing force in world axes, F_y cos θ and F_z cos θ in a planar flight,
// before body drag and gravity; heading ψ and bank β of MODEL.md §8).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "physics/simulation.h"

namespace papilio::io {

enum class TrajectoryFormat { csv, json };

// From the file's extension (.csv or .json); InputError otherwise.
TrajectoryFormat trajectory_format_for(const std::filesystem::path& path);

std::string trajectory_csv(const std::vector<physics::TrajectorySample>& samples);
std::string trajectory_json(const std::vector<physics::TrajectorySample>& samples);

// Every sample of a trajectory file is held in memory and written: 5 million
// rows, about 800 MB of CSV. InputError naming `option` when `steps` RK4
// steps written every `stride`th would hold more, suggesting --stride.
inline constexpr double kMaxTrajectorySamples = 5e6;
void check_trajectory_samples(std::int64_t steps, std::int64_t stride, const std::string& option);

// Writes atomically: the file is complete or absent.
void write_trajectory(const std::filesystem::path& path,
                      const std::vector<physics::TrajectorySample>& samples);

}  // namespace papilio::io
