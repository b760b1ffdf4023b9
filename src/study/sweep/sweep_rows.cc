#include "study/sweep/sweep_rows.h"

#include <algorithm>
#include <cmath>

#include "base/input_error.h"
#include "base/number_format.h"
#include "base/output_file.h"

namespace ppcbed {
namespace {

std::string Num(double x) { return std::isfinite(x) ? FormatDouble(x) : ""; }

}  // namespace

const std::vector<std::string>& SweepMetricColumns() {
  static const std::vector<std::string> columns = {
      "status",     "failure_time", "max_e_over_P",       "settling_time",      "peak_abs_u",        "peak_abs_v",
      "saturated_fraction", "iae",  "final_abs_e",        "final_delta",        "end_time",          "spec_kept",
      "max_e_over_rho", "spec_first_exit", "u_squared_integral", "u_total_variation", "time_saturated", "chattering",
      "message"};
  return columns;
}

const std::vector<std::string>& SweepStatuses() {
  static const std::vector<std::string> statuses = {"ok", "violated", "diverged", "unbounded", "interrupted", "invalid"};
  return statuses;
}

std::string SweepHeader(const SweepGrid& grid) {
  std::vector<std::string> fields = {"index", "controller"};
  for (const auto& axis : grid.axes()) fields.push_back(axis.key);
  for (const auto& c : SweepMetricColumns()) fields.push_back(c);
  return CsvLine(fields);
}

std::string SweepRowPrefix(const SweepGrid& grid, const GridPoint& point, const std::string& controller) {
  std::string row = std::to_string(point.index) + "," + CsvField(controller);
  for (size_t a = 0; a < grid.axes().size(); ++a) row.append(",").append(CsvField(grid.axes()[a].values[point.coordinates[a]]));
  return row;
}

namespace {

// The spec's columns: empty without a spec: section.
std::string SpecFields(const std::optional<SpecMetrics>& spec) {
  if (!spec) return ",,";
  return std::string(spec->kept ? "true" : "false") + "," + Num(spec->max_e_over_rho) + "," +
         (spec->first_exit ? Num(*spec->first_exit) : "");
}

std::string EffortFields(const EffortMetrics& e) {
  return Num(e.u_squared_integral) + "," + Num(e.u_total_variation) + "," + Num(e.time_saturated) + "," +
         Num(e.chattering);
}

}  // namespace

std::string SweepMetrics(const RunMetrics& m) {
  return std::string(ToString(m.status)) + "," + (m.failure_time ? Num(*m.failure_time) : "") + "," +
         (m.has_funnel ? Num(m.max_e_over_P) : "") + "," + (m.settling_time ? Num(*m.settling_time) : "") + "," +
         Num(m.peak_abs_u) + "," + Num(m.peak_abs_v) + "," + Num(m.saturated_fraction) + "," + Num(m.iae) + "," +
         Num(m.final_abs_e) + "," + Num(FinalValue(m, OutputRole::kDecayRate)) + "," + Num(m.end_time) + "," +
         SpecFields(m.spec) + "," + EffortFields(m.effort) + "," + CsvField(m.reason);
}

std::string SweepInvalid(const std::string& message) {
  // "invalid", an empty field for each metric between status and message, the message.
  return "invalid" + std::string(SweepMetricColumns().size() - 1, ',') + CsvField(message);
}

long SweepRowIndex(const CsvTable& csv, size_t row) {
  const std::string& field = csv.rows[row].at(0);
  try {
    size_t used = 0;
    const long index = std::stol(field, &used);
    if (used == field.size() && index >= 0) return index;
  } catch (const std::logic_error&) {
  }
  throw InputError(csv.Where(row) + ": index '" + field + "' is not a grid index");
}

void WriteSortedSweepCsv(const std::string& path, CsvTable csv) {
  std::vector<size_t> order(csv.rows.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<long> index(csv.rows.size());
  for (size_t i = 0; i < index.size(); ++i) index[i] = SweepRowIndex(csv, i);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return index[a] < index[b]; });
  std::string text = CsvLine(csv.header) + "\n";
  for (size_t i : order) text += CsvLine(csv.rows[i]) + "\n";
  WriteFileAtomically(path, text);
}

}  // namespace ppcbed
