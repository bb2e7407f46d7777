#pragma once
// JSON documents the commands print, built from physics results.

#include <nlohmann/json.hpp>

#include "physics/simulation.h"

namespace papilio::cli {

inline nlohmann::ordered_json summary_json(const physics::FlightSummary& s) {
  nlohmann::ordered_json j;
  j["mean_forward_speed_m_s"] = s.mean_forward_speed_m_s;
  j["mean_climb_rate_m_s"] = s.mean_climb_rate_m_s;
  j["averaged_over_s"] = {s.final_t_s / 2, s.final_t_s};
  j["min_y_m"] = s.min_y_m;
  j["min_y_time_s"] = s.min_y_time_s;
  j["max_y_m"] = s.max_y_m;
  j["final"] = {{"t", s.final_t_s},
                {"y", s.final_state.y_m},
                {"z", s.final_state.z_m},
                {"vy", s.final_state.vy_m_s},
                {"vz", s.final_state.vz_m_s}};
  j["steps"] = s.steps;
  return j;
}

}  // namespace papilio::cli
