#include "io/controls/control_file.h"

#include <array>
#include <cmath>

#include "base/input_error.h"
#include "base/number_text.h"
#include "base/stop_request.h"
#include "io/file/atomic_file.h"
#include "io/file/csv_table.h"
#include "io/file/number_text.h"
#include "io/file/text_file.h"

namespace papilio::io {
namespace {

constexpr std::array<std::string_view, 5> kColumns = {"t_start_s", "t_end_s", "stroke", "phi_deg",
                                                      "bank_deg"};
// Written times are exact to the last digit; a hand-written 0.025 is within this.
constexpr double kTimeToleranceS = 1e-6;

std::string at(std::string_view source, const CsvRow& row) {
  return std::string(source) + ":" + std::to_string(row.line) + ": ";
}

void check_header(const CsvTable& table, std::string_view source) {
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    if (c >= table.header.size() || table.header[c] != kColumns[c])
      throw InputError(std::string(source) +
                       ": the header must begin t_start_s,t_end_s,stroke,phi_deg,bank_deg "
                       "(column " +
                       std::to_string(c + 1) + " is '" +
                       (c < table.header.size() ? std::string(table.header[c]) : "") + "')");
  }
}

void check_time(double got, double want, std::string_view column, std::int64_t k,
                std::string_view where) {
  if (std::abs(got - want) > kTimeToleranceS)
    throw InputError(std::string(where) + std::string(column) + " of half-stroke " +
                     std::to_string(k) + " must be " + message_number(want) +
                     " (stroke reversals are at (2k+1)/(4f) s), got " + message_number(got));
}

double bounded(double value, double limit, std::string_view column, std::string_view where) {
  if (std::abs(value) > limit)
    throw InputError(std::string(where) + std::string(column) + " must be within ±" +
                     message_number(limit) + ", got " + message_number(value));
  return value;
}

}  // namespace

physics::ControlSchedule parse_control_schedule(std::string_view text, std::string_view source,
                                                const physics::StrokeParams& stroke,
                                                const physics::SimulationParams& simulation) {
  const CsvTable table = parse_csv(text, source, kMaxScheduleRows);
  check_header(table, source);
  if (table.rows.empty())
    throw InputError(std::string(source) + ": no rows; a schedule has one row per half-stroke");
  physics::ControlSchedule schedule;
  schedule.half_strokes.reserve(table.rows.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if ((i & 0xFFFF) == 0) throw_if_stop_requested();
    const CsvRow& row = table.rows[i];
    const std::string where = at(source, row);
    const auto k = static_cast<std::int64_t>(i);
    const bool last = i + 1 == table.rows.size();
    const double t_start = csv_number(row, 0, table, source);
    const double t_end = csv_number(row, 1, table, source);
    check_time(t_start, physics::half_stroke_start_s(stroke, k), "t_start_s", k, where);
    const double reversal = physics::half_stroke_end_s(stroke, k);
    if (!last) check_time(t_end, reversal, "t_end_s", k, where);
    if (last && !(t_end > t_start && t_end <= reversal + kTimeToleranceS))
      throw InputError(where +
                       "t_end_s of the last row must lie after its t_start_s and at or "
                       "before the reversal at " +
                       message_number(reversal) + " s, got " + message_number(t_end));
    const std::string_view want_stroke = k % 2 == 0 ? "up" : "down";
    if (row.fields[2] != want_stroke)
      throw InputError(where + "stroke of half-stroke " + std::to_string(k) + " must be '" +
                       std::string(want_stroke) + "' (half-strokes alternate from 'up' at t = 0)");
    const double phi = csv_number(row, 3, table, source);
    const double bank = csv_number(row, 4, table, source);
    schedule.half_strokes.push_back({bounded(phi, physics::kMaxAbsPhiDeg, "phi_deg", where),
                                     bounded(bank, physics::kMaxAbsBankDeg, "bank_deg", where)});
    if (last) schedule.end_s = t_end;
  }
  // The flight runs a whole number of steps, as simulation.duration_s must.
  const double steps = schedule.end_s / simulation.time_step_s;
  const double whole = std::round(steps);
  if (whole < 1 || std::abs(whole * simulation.time_step_s - schedule.end_s) > 1e-9)
    throw InputError(std::string(source) + ": the flight's end, " + message_number(schedule.end_s) +
                     " s, must be a whole number of simulation.time_step_s = " +
                     message_number(simulation.time_step_s) + " s");
  if (steps > physics::kMaxSimulationSteps)
    throw InputError(std::string(source) + ": the flight would take " + message_number(steps) +
                     " steps of simulation.time_step_s; at most " +
                     std::to_string(static_cast<std::int64_t>(physics::kMaxSimulationSteps)));
  schedule.end_s = whole * simulation.time_step_s;
  return schedule;
}

physics::ControlSchedule read_control_schedule(const std::filesystem::path& file,
                                               const physics::StrokeParams& stroke,
                                               const physics::SimulationParams& simulation) {
  const std::string text = read_text_file(file, kMaxScheduleFileBytes, "control schedule");
  return parse_control_schedule(text, file.string(), stroke, simulation);
}

std::string control_schedule_csv(const physics::ControlSchedule& schedule,
                                 const physics::StrokeParams& stroke) {
  std::string out = "t_start_s,t_end_s,stroke,phi_deg,bank_deg\n";
  const auto n = static_cast<std::int64_t>(schedule.half_strokes.size());
  for (std::int64_t k = 0; k < n; ++k) {
    const auto& c = schedule.half_strokes[static_cast<std::size_t>(k)];
    append_number(out, physics::half_stroke_start_s(stroke, k));
    out += ',';
    append_number(out, k + 1 == n ? schedule.end_s : physics::half_stroke_end_s(stroke, k));
    out += k % 2 == 0 ? ",up," : ",down,";
    append_number(out, c.phi_deg);
    out += ',';
    append_number(out, c.bank_deg);
    out += '\n';
  }
  return out;
}

void write_control_schedule(const std::filesystem::path& file,
                            const physics::ControlSchedule& schedule,
                            const physics::StrokeParams& stroke) {
  write_file_atomically(file, control_schedule_csv(schedule, stroke));
}

}  // namespace papilio::io
