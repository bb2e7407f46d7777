#pragma once
// Control schedule files (docs/planner.md): CSV with the header
//   t_start_s,t_end_s,stroke,phi_deg,bank_deg[,more columns...]
// one row per half-stroke, contiguous from t = 0; row k spans half-stroke k of
// the stroke (k even: up), and the last row's t_end_s is the end of the flight.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "physics/controls.h"
#include "physics/params.h"

namespace papilio::io {

// A schedule as long as the longest flight a scene may ask for (10 Hz, 1e9 steps
// of the default 1/12000 s is 1.7 million half-strokes), and the file that holds it.
inline constexpr std::size_t kMaxScheduleRows = 2'000'000;
inline constexpr std::uintmax_t kMaxScheduleFileBytes = std::uintmax_t{256} << 20;

// Checks every row against the stroke (each half-stroke's times, within 1 µs,
// and its direction), φ and β against their bounds, and the end against the time step.
// InputError naming the file, line, column and what is allowed.
physics::ControlSchedule parse_control_schedule(std::string_view text, std::string_view source,
                                                const physics::StrokeParams& stroke,
                                                const physics::SimulationParams& simulation);
physics::ControlSchedule read_control_schedule(const std::filesystem::path& file,
                                               const physics::StrokeParams& stroke,
                                               const physics::SimulationParams& simulation);

// Shortest decimal that reads back to the same double, so a written schedule replays bit
// for bit.
std::string control_schedule_csv(const physics::ControlSchedule& schedule,
                                 const physics::StrokeParams& stroke);
// Atomically: the file is complete or absent.
void write_control_schedule(const std::filesystem::path& file,
                            const physics::ControlSchedule& schedule,
                            const physics::StrokeParams& stroke);

}  // namespace papilio::io
