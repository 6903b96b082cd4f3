#include "apfield/io/study_output.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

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

/// The column of `metric` in a basin CSV.
std::size_t basin_column(Metric metric) {
  const std::string header = basin_csv_header();  // the columns below are views into it
  const std::vector<std::string_view> columns = split(header, ',');
  return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), to_string(metric)) -
                                  columns.begin());
}

/// One data row of a basin CSV, newline included, or what is wrong with it.
Result<BasinRow, std::string> read_basin_row(std::string_view row) {
  static const std::size_t columns = split(basin_csv_header(), ',').size();
  static const std::size_t time_column = basin_column(Metric::time_to_reach);
  static const std::size_t length_column = basin_column(Metric::path_length);
  const std::vector<std::string_view> fields = split(row.substr(0, row.size() - 1), ',');
  if (fields.size() != columns) {
    return "expected " + std::to_string(columns) + " fields, got " + std::to_string(fields.size());
  }
  const auto x = read_number(fields[0]);
  const auto y = read_number(fields[1]);
  const auto outcome = outcome_from_string(fields[2]);
  if (!x || !y || !outcome) return std::string("expected x, y and an outcome name at the start");
  BasinRow parsed{.start = {*x, *y},
                  .cell = {*outcome, std::nullopt},
                  .path_length = read_number(fields[length_column]),
                  .text = std::string(row)};
  if (!fields[time_column].empty()) {
    parsed.cell.time_to_reach = read_number(fields[time_column]);
    if (!parsed.cell.time_to_reach) return std::string("time_to_reach is not a number");
  }
  return parsed;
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

Result<std::vector<BasinRow>, Error> parse_basin_csv(std::string_view text,
                                                     const std::string& file) {
  const std::string header = basin_csv_header();
  std::vector<BasinRow> rows;
  std::size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      return input_error({file, line, 0}, "the last line has no newline: the file is cut short");
    }
    const std::string_view row = text.substr(start, end - start + 1);
    start = end + 1;
    if (line == 1) {
      if (row.substr(0, row.size() - 1) != header) {
        return input_error({file, 1, 1}, "not a basin CSV: the header must be " + header);
      }
      continue;
    }
    auto parsed = read_basin_row(row);
    if (!parsed) return input_error({file, line, 0}, parsed.error());
    rows.push_back(std::move(parsed).value());
  }
  if (line == 0) return input_error({file, 0, 0}, "the file is empty");
  return rows;
}

Result<std::vector<BasinRow>, Error> load_basin_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return input_error({file.string()}, "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_basin_csv(text.str(), file.string());
}

namespace {

/// Where the grid's cell under `start` is, or nothing when `start` is no cell centre of it.
std::optional<std::size_t> cell_at(const Workspace& w, int grid, const Vec2& start) {
  const double column = std::floor((start.x() - w.x_min) / (w.x_max - w.x_min) * grid);
  const double line = std::floor((start.y() - w.y_min) / (w.y_max - w.y_min) * grid);
  if (column < 0 || column >= grid || line < 0 || line >= grid) return std::nullopt;
  const std::size_t index = static_cast<std::size_t>(line) * static_cast<std::size_t>(grid) +
                            static_cast<std::size_t>(column);
  if (cell_center(w, grid, index) != start) return std::nullopt;
  return index;
}

/// The shards' rows in cell order, or why they are not one whole map.
Result<std::vector<const BasinRow*>, std::string> order_cells(
    const Workspace& workspace, int grid, const std::vector<std::vector<BasinRow>>& shards) {
  std::vector<const BasinRow*> ordered(
      static_cast<std::size_t>(grid) * static_cast<std::size_t>(grid), nullptr);
  for (const std::vector<BasinRow>& shard : shards) {
    for (const BasinRow& row : shard) {
      const std::string at = std::to_string(row.start.x()) + ", " + std::to_string(row.start.y());
      const auto index = cell_at(workspace, grid, row.start);
      if (!index) {
        return "a row starts at (" + at +
               "), which is no cell centre of this scenario's map: were the shards made from "
               "another scenario?";
      }
      if (ordered[*index]) {
        return "the cell at (" + at + ") is in two shards: a shard is given twice";
      }
      ordered[*index] = &row;
    }
  }
  return ordered;
}

/// Simulates the first cell of every shard again and compares it with the shard's row, so that
/// shards of another scenario, or of other options, are refused rather than drawn over this one.
/// The comparison allows for rounding, as the shards may come from machines with other vector
/// units; the new row is compared as the CSV holds it.
std::optional<std::string> check_first_rows(const Scenario& scenario, const BasinSpec& spec,
                                            const std::vector<std::vector<BasinRow>>& shards) {
  for (const std::vector<BasinRow>& shard : shards) {
    if (shard.empty()) continue;
    const BasinRow& stored = shard.front();
    const std::size_t cell = *cell_at(scenario.workspace, spec.grid, stored.start);
    const auto again = simulate_basin(scenario, spec, {cell, cell + 1});
    const BasinRow expected =
        read_basin_row(basin_csv_row(stored.start, again->front(), scenario.simulation.settings.dt))
            .value();
    const bool same_length = expected.path_length && stored.path_length
                                 ? std::abs(*stored.path_length - *expected.path_length) <=
                                       1e-9 * (1.0 + *expected.path_length)
                                 : expected.path_length == stored.path_length;
    if (expected.cell.outcome != stored.cell.outcome || !same_length) {
      return "the shard row for the start at " + shortest(stored.start.x()) + ", " +
             shortest(stored.start.y()) + " is not what " + scenario.title +
             " gives there: were the shards made from another scenario, or with other "
             "--heading, --headings options?";
    }
  }
  return std::nullopt;
}

}  // namespace

Result<MergedBasin, std::string> merge_basin_shards(
    const Scenario& scenario, const BasinSpec& spec,
    const std::vector<std::vector<BasinRow>>& shards, std::optional<int> grid) {
  std::size_t rows = 0;
  for (const std::vector<BasinRow>& shard : shards) rows += shard.size();
  const auto side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(rows))));
  if (side < 2 || static_cast<std::size_t>(side) * static_cast<std::size_t>(side) != rows) {
    return "the shards hold " + std::to_string(rows) +
           " rows, not the N x N cells of a whole map: a shard is missing or given twice";
  }
  if (grid && *grid != side) {
    return "the shards hold a " + std::to_string(side) + " x " + std::to_string(side) +
           " map, not --grid " + std::to_string(*grid);
  }
  BasinSpec whole = spec;
  whole.grid = side;
  auto ordered = order_cells(scenario.workspace, side, shards);
  if (!ordered) return ordered.error();
  if (auto failure = check_first_rows(scenario, whole, shards)) return *failure;
  MergedBasin merged{.map = {.grid = side}, .csv = basin_csv_header() + '\n'};
  for (const BasinRow* row : ordered.value()) {
    merged.csv += row->text;
    merged.map.cells.push_back(row->cell);
  }
  return merged;
}

}  // namespace apfield
