#pragma once
// Trajectory files of `papilio simulate --out` (DESIGN.md): CSV or JSON by extension.
// Columns: t,y,z,vy,vz,theta,omega,phi,fy,fz (SI; fy, fz are eq. 11's wing
// forces F_y cos θ, F_z cos θ before body drag and gravity).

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

// Writes atomically: the file is complete or absent.
void write_trajectory(const std::filesystem::path& path,
                      const std::vector<physics::TrajectorySample>& samples);

}  // namespace papilio::io
