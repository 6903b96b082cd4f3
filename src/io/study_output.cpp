#include "apfield/io/study_output.h"

#include <charconv>
#include <cmath>

#include "apfield/core/number_format.h"
#include "apfield/io/run_output.h"

namespace apfield {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(separator, start);
    parts.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::optional<double> read_number(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::string basin_csv_header() { return "x,y," + summary_csv_header(); }

std::string basin_csv_row(const Vec2& start, const RunSummary& run, double dt) {
  return shortest(start.x()) + ',' + shortest(start.y()) + ',' + summary_csv_cells(run, dt) + '\n';
}

std::string sweep_csv(const SweepPlan& plan, const std::vector<SimulationResult>& results) {
  std::string csv;
  for (const SweepAxis& axis : plan.axes) csv += csv_field(axis.key) + ',';
  csv += summary_csv_header() + '\n';
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    const SweepRun& run = plan.runs[r];
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      csv += csv_field(plan.axes[a].values[run.value_index[a]]) + ',';
    }
    csv += summary_csv_cells(results[r], run.scenario.simulation.settings.dt) + '\n';
  }
  return csv;
}

Result<std::vector<BasinRow>, InputError> parse_basin_csv(std::string_view text,
                                                          const std::string& file) {
  const std::string header = basin_csv_header();
  const std::vector<std::string_view> columns = split(header, ',');
  std::size_t time_column = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == to_string(Metric::time_to_reach)) time_column = c;
  }
  std::vector<BasinRow> rows;
  std::size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      return InputError{file, line, 0, "the last line has no newline: the file is cut short"};
    }
    const std::string_view row = text.substr(start, end - start);
    const std::string_view with_newline = text.substr(start, end - start + 1);
    start = end + 1;
    if (line == 1) {
      if (row != header) {
        return InputError{file, 1, 1, "not a basin CSV: the header must be " + header};
      }
      continue;
    }
    const std::vector<std::string_view> fields = split(row, ',');
    if (fields.size() != columns.size()) {
      return InputError{file, line, 0,
                        "expected " + std::to_string(columns.size()) + " fields, got " +
                            std::to_string(fields.size())};
    }
    const auto x = read_number(fields[0]);
    const auto y = read_number(fields[1]);
    const auto outcome = outcome_from_string(fields[2]);
    if (!x || !y || !outcome) {
      return InputError{file, line, 0, "expected x, y and an outcome name at the start"};
    }
    BasinRow parsed{
        .start = {*x, *y}, .cell = {*outcome, std::nullopt}, .text = std::string(with_newline)};
    if (!fields[time_column].empty()) {
      parsed.cell.time_to_reach = read_number(fields[time_column]);
      if (!parsed.cell.time_to_reach) {
        return InputError{file, line, 0, "time_to_reach is not a number"};
      }
    }
    rows.push_back(std::move(parsed));
  }
  if (line == 0) return InputError{file, 0, 0, "the file is empty"};
  return rows;
}

}  // namespace apfield
