#include "apfield/io/basin_shards.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "apfield/core/number_format.h"
#include "apfield/core/outcome.h"
#include "apfield/core/parallel.h"

namespace apfield {
namespace {

/// What the sidecar's "format" key says, so that another JSON file beside a CSV is not taken for
/// one.
constexpr std::string_view kSidecarFormat = "apfield basin shard 1";

/// The most bytes a sidecar may have: apfield writes about 300.
constexpr std::uintmax_t kMaxSidecarBytes = 64 * 1024;

/// The most shards a map is cut into, as --shard K/N allows.
constexpr int kMaxShards = 100'000;

/// How much of a shard each merging thread reads at a time.
constexpr std::size_t kMergeBlockBytes = 4 << 20;

std::string hex32(std::uint32_t value) {
  std::array<char, 8> digits{};
  const auto end = std::to_chars(digits.data(), digits.data() + digits.size(), value, 16).ptr;
  const auto length = static_cast<std::size_t>(end - digits.data());
  return std::string(8 - length, '0') + std::string(digits.data(), end);
}

Error bad_input(std::string message) { return {ErrorKind::bad_input, std::move(message)}; }

/// "shard3.csv" as the user named it.
std::string name(const std::filesystem::path& file) { return file.string(); }

/// A sidecar's key that is missing or holds what apfield does not write there.
struct BadKey {
  std::string message;
};

/// The value of `key` in the sidecar, a number within [low, high]; throws BadKey.
template <typename T>
T field(const nlohmann::json& sidecar, const char* key, T low = std::numeric_limits<T>::lowest(),
        T high = std::numeric_limits<T>::max()) {
  const auto found = sidecar.find(key);
  if (found == sidecar.end()) throw BadKey{std::string("has no \"") + key + "\""};
  const BadKey wrong{std::string("\"") + key + "\" is " + found->dump() +
                     ", not a value apfield writes there"};
  if constexpr (std::is_arithmetic_v<T>) {
    if (!found->is_number()) throw wrong;
  } else {
    if (!found->is_string()) throw wrong;
  }
  const T value = found->get<T>();
  if constexpr (std::is_arithmetic_v<T>) {
    if (!(value >= low && value <= high) || found->get<double>() != static_cast<double>(value)) {
      throw wrong;
    }
  }
  return value;
}

/// The identity the sidecar's JSON holds; throws BadKey.
ShardIdentity read_identity(const nlohmann::json& sidecar) {
  if (!sidecar.is_object()) throw BadKey{"is not a JSON object"};
  if (field<std::string>(sidecar, "format") != kSidecarFormat) {
    throw BadKey{"does not say \"format\": \"" + std::string(kSidecarFormat) + "\""};
  }
  ShardIdentity identity{.scenario_sha256 = field<std::string>(sidecar, "scenario_sha256"),
                         .grid = field<int>(sidecar, "grid", 2, kMaxBasinGrid),
                         .heading = std::nullopt,
                         .headings = field<int>(sidecar, "headings", 1, kMaxBasinHeadings),
                         .shard = {},
                         .rows = field<std::uint64_t>(sidecar, "rows"),
                         .bytes = field<std::uint64_t>(sidecar, "bytes"),
                         .crc32 = 0};
  const int count = field<int>(sidecar, "shards", 1, kMaxShards);
  identity.shard = {field<int>(sidecar, "shard", 1, count) - 1, count};
  if (!sidecar.contains("heading") || !sidecar["heading"].is_null()) {
    identity.heading = field<double>(sidecar, "heading", -1e9, 1e9);
  }
  const std::string crc = field<std::string>(sidecar, "crc32");
  const auto [end, error] =
      std::from_chars(crc.data(), crc.data() + crc.size(), identity.crc32, 16);
  if (crc.size() != 8 || error != std::errc() || end != crc.data() + crc.size()) {
    throw BadKey{"\"crc32\" is \"" + crc + "\", not 8 hexadecimal digits"};
  }
  const auto cells =
      static_cast<std::size_t>(identity.grid) * static_cast<std::size_t>(identity.grid);
  const std::size_t expected = shard_range(cells, identity.shard).size();
  if (identity.rows != expected) {
    throw BadKey{"says " + std::to_string(identity.rows) + " rows, but shard " +
                 std::to_string(identity.shard.index + 1) + " of " + std::to_string(count) +
                 " of a " + std::to_string(identity.grid) + " x " + std::to_string(identity.grid) +
                 " map has " + std::to_string(expected)};
  }
  return identity;
}

/// "heading 0.8 rad", "8 headings", or "the scenario's start heading".
std::string heading_options(std::optional<double> heading, int headings) {
  if (heading) return "heading " + shortest(*heading) + " rad";
  if (headings > 1) return std::to_string(headings) + " headings";
  return "the scenario's start heading";
}

/// "10–16", "2, 5–7 and 10": the sorted numbers, runs written as ranges.
std::string number_ranges(const std::vector<int>& numbers) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < numbers.size();) {
    std::size_t j = i;
    while (j + 1 < numbers.size() && numbers[j + 1] == numbers[j] + 1) ++j;
    parts.push_back(j == i ? std::to_string(numbers[i])
                           : std::to_string(numbers[i]) + "\u2013" + std::to_string(numbers[j]));
    i = j + 1;
  }
  std::string text;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    text += (p == 0 ? "" : p + 1 == parts.size() ? " and " : ", ") + parts[p];
  }
  return text;
}

/// Why the shard was not made for this merge, if it was not.
std::optional<Error> check_origin(const std::filesystem::path& file, const ShardIdentity& identity,
                                  const MergeRequest& request) {
  if (identity.scenario_sha256 != request.scenario_sha256) {
    return bad_input(name(file) + " was made from a scenario file with SHA-256 " +
                     identity.scenario_sha256.substr(0, 12) + "..., not from " +
                     request.scenario_file + " (" + request.scenario_sha256.substr(0, 12) +
                     "...): another scenario, or the file changed since");
  }
  if (identity.heading != request.heading ||
      (!identity.heading && identity.headings != request.headings)) {
    return bad_input(name(file) + " was made with " +
                     heading_options(identity.heading, identity.headings) + ", not with " +
                     heading_options(request.heading, request.headings) +
                     " as this merge is: give merge the --heading or --headings basin had");
  }
  if (request.grid && *request.grid != identity.grid) {
    return bad_input(name(file) + " holds cells of a " + std::to_string(identity.grid) + " x " +
                     std::to_string(identity.grid) + " map, not of --grid " +
                     std::to_string(*request.grid));
  }
  return std::nullopt;
}

/// Why the shards are not one whole set, each once, if they are not; else `order` gets the
/// index in `files` of each shard in turn.
std::optional<Error> check_numbers(const std::vector<std::filesystem::path>& files,
                                   const std::vector<ShardIdentity>& identities,
                                   std::vector<std::size_t>& order) {
  const ShardIdentity& first = identities.front();
  for (std::size_t i = 1; i < files.size(); ++i) {
    const ShardIdentity& identity = identities[i];
    if (identity.grid != first.grid) {
      return bad_input(name(files[i]) + " holds cells of a " + std::to_string(identity.grid) +
                       " x " + std::to_string(identity.grid) + " map, " + name(files[0]) +
                       " of a " + std::to_string(first.grid) + " x " + std::to_string(first.grid) +
                       " one: they are not shards of one map");
    }
    if (identity.shard.count != first.shard.count) {
      return bad_input(name(files[i]) + " is one of " + std::to_string(identity.shard.count) +
                       " shards, " + name(files[0]) + " one of " +
                       std::to_string(first.shard.count) + ": they are not one set");
    }
  }
  const auto count = static_cast<std::size_t>(first.shard.count);
  std::vector<std::optional<std::size_t>> file_of(count);
  for (std::size_t i = 0; i < files.size(); ++i) {
    auto& taken = file_of[static_cast<std::size_t>(identities[i].shard.index)];
    if (taken) {
      return bad_input(name(files[*taken]) + " and " + name(files[i]) + " are both shard " +
                       std::to_string(identities[i].shard.index + 1) + " of " +
                       std::to_string(count) + ": give each shard once");
    }
    taken = i;
  }
  std::vector<int> missing;
  for (std::size_t k = 0; k < count; ++k) {
    if (!file_of[k]) missing.push_back(static_cast<int>(k) + 1);
  }
  if (!missing.empty()) {
    const bool one = missing.size() == 1;
    return bad_input((one ? "shard " : "shards ") + number_ranges(missing) + " of " +
                     std::to_string(count) + (one ? " is" : " are") +
                     " missing: merge needs the CSV of every shard");
  }
  order.clear();
  for (const auto& file : file_of) order.push_back(*file);
  return std::nullopt;
}

/// Why the shard's file is not as long as its sidecar says, if it is not.
std::optional<Error> check_size(const std::filesystem::path& file, const ShardIdentity& identity) {
  std::error_code failure;
  const std::uintmax_t size = std::filesystem::file_size(file, failure);
  if (failure) return bad_input(name(file) + ": cannot read the file: " + failure.message());
  if (size < identity.bytes) {
    return bad_input(name(file) + " is cut short: it has " + std::to_string(size) + " of the " +
                     std::to_string(identity.bytes) + " bytes apfield wrote");
  }
  if (size > identity.bytes) {
    return bad_input(name(file) + " has " + std::to_string(size) + " bytes, not the " +
                     std::to_string(identity.bytes) + " apfield wrote: it was changed since");
  }
  return std::nullopt;
}

/// The columns merge reads of a basin CSV row.
struct RowLayout {
  std::size_t columns = 0;
  std::size_t time_to_reach = 0;
};

RowLayout row_layout() {
  const std::string header = basin_csv_header();
  const std::string before = header.substr(0, header.find(",time_to_reach"));
  return {static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1,
          static_cast<std::size_t>(std::count(before.begin(), before.end(), ',')) + 1};
}

/// The cell a data row (without its newline) holds, or nothing when it is no basin CSV row.
std::optional<BasinCell> read_cell(std::string_view row, const RowLayout& layout) {
  std::string_view outcome;
  std::string_view time;
  std::size_t column = 0;
  for (std::size_t start = 0;; ++column) {
    const std::size_t comma = row.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? row.size() : comma;
    if (column == 2) outcome = row.substr(start, end - start);
    if (column == layout.time_to_reach) time = row.substr(start, end - start);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const auto parsed = outcome_from_string(outcome);
  if (column + 1 != layout.columns || !parsed) return std::nullopt;
  BasinCell cell{.outcome = *parsed, .time_to_reach = std::nullopt};
  if (time.empty()) return cell;
  double value = 0;
  const auto [end, error] = std::from_chars(time.data(), time.data() + time.size(), value);
  if (error != std::errc() || end != time.data() + time.size()) return std::nullopt;
  cell.time_to_reach = value;
  return cell;
}

/// Reads one shard: its cells into `cells`, its data rows into `csv` (when given) from `offset`;
/// the error naming the file when it is not what its sidecar says.
std::optional<Error> merge_shard(const std::filesystem::path& file, const ShardIdentity& identity,
                                 std::span<BasinCell> cells, StagedFile* csv,
                                 std::uint64_t offset) {
  static const RowLayout layout = row_layout();
  const std::string header = basin_csv_header();
  std::ifstream in(file, std::ios::binary);
  if (!in) return bad_input(name(file) + ": cannot read the file");
  std::vector<char> buffer(kMergeBlockBytes);
  Crc32 crc;
  std::size_t kept = 0;  // an unfinished line, moved to the buffer's front
  std::size_t row = 0;   // data rows read
  bool header_read = false;
  std::optional<std::string> malformed;  // the first thing wrong with the rows
  while (in) {
    in.read(buffer.data() + kept, static_cast<std::streamsize>(buffer.size() - kept));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    crc.update({buffer.data() + kept, got});
    const char* const end = buffer.data() + kept + got;
    const char* line = buffer.data();
    const char* rows_begin = line;
    while (const auto* newline = static_cast<const char*>(
               std::memchr(line, '\n', static_cast<std::size_t>(end - line)))) {
      const std::string_view text(line, static_cast<std::size_t>(newline - line));
      line = newline + 1;
      if (!header_read) {
        header_read = true;
        rows_begin = line;
        if (text != header) malformed = "line 1 is not the basin CSV header";
        continue;
      }
      if (malformed) continue;
      const auto cell = row < cells.size() ? read_cell(text, layout) : std::nullopt;
      if (!cell) {
        malformed = "line " + std::to_string(row + 2) + " is not one of the " +
                    std::to_string(cells.size()) + " rows of a basin CSV shard";
        continue;
      }
      cells[row++] = *cell;
    }
    if (csv && line > rows_begin && !malformed) {
      const std::string_view rows(rows_begin, static_cast<std::size_t>(line - rows_begin));
      if (auto error = csv->write_at(offset, rows)) return error;
      offset += rows.size();
    }
    kept = static_cast<std::size_t>(end - line);
    if (kept == buffer.size()) {
      return bad_input(name(file) + ": a line longer than " + std::to_string(buffer.size()) +
                       " bytes: not a basin CSV");
    }
    std::memmove(buffer.data(), line, kept);
  }
  if (crc.value() != identity.crc32) {
    return bad_input(name(file) + " was changed since apfield wrote it: its CRC-32 is " +
                     hex32(crc.value()) + ", " + name(shard_sidecar_path(file)) + " says " +
                     hex32(identity.crc32));
  }
  if (kept != 0 && !malformed) malformed = "the last line has no newline";
  if (row != cells.size() && !malformed) malformed = "it holds " + std::to_string(row) + " rows";
  if (malformed) {
    return bad_input(name(file) + ": " + *malformed + ", though its CRC-32 is what " +
                     name(shard_sidecar_path(file)) + " says: was the sidecar written by hand?");
  }
  return std::nullopt;
}

}  // namespace

std::filesystem::path shard_sidecar_path(const std::filesystem::path& csv) {
  return csv.string() + ".meta.json";
}

std::string shard_sidecar_json(const ShardIdentity& identity) {
  const nlohmann::ordered_json sidecar{
      {"format", kSidecarFormat},
      {"scenario_sha256", identity.scenario_sha256},
      {"grid", identity.grid},
      {"heading", identity.heading ? nlohmann::ordered_json(*identity.heading) : nullptr},
      {"headings", identity.headings},
      {"shard", identity.shard.index + 1},
      {"shards", identity.shard.count},
      {"rows", identity.rows},
      {"bytes", identity.bytes},
      {"crc32", hex32(identity.crc32)}};
  return sidecar.dump(2) + "\n";
}

Result<ShardIdentity, Error> load_shard_identity(const std::filesystem::path& csv) {
  const std::filesystem::path sidecar = shard_sidecar_path(csv);
  std::error_code failure;
  const std::uintmax_t size = std::filesystem::file_size(sidecar, failure);
  if (failure) {
    return input_error({name(csv)}, "no " + name(sidecar.filename()) +
                                        " beside it to say which shard it is (apfield basin "
                                        "--shard K/N --csv FILE writes both)");
  }
  if (size > kMaxSidecarBytes) {
    return input_error({name(sidecar)}, std::to_string(size) +
                                            " bytes: not a shard's sidecar, which apfield writes "
                                            "in a few hundred");
  }
  std::ifstream in(sidecar, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return read_identity(nlohmann::json::parse(text.str()));
  } catch (const nlohmann::json::parse_error& error) {
    return input_error({name(sidecar)}, std::string("not JSON: ") + error.what());
  } catch (const BadKey& bad) {
    return input_error({name(sidecar)}, bad.message + ": not a sidecar apfield wrote");
  }
}

Result<ShardSet, Error> check_shard_set(const std::vector<std::filesystem::path>& files,
                                        const MergeRequest& request) {
  assert(!files.empty());
  std::vector<ShardIdentity> identities;
  for (const std::filesystem::path& file : files) {
    auto identity = load_shard_identity(file);
    if (!identity) return identity.error();
    if (auto failure = check_origin(file, identity.value(), request)) return *failure;
    identities.push_back(std::move(identity).value());
  }
  std::vector<std::size_t> order;
  if (auto failure = check_numbers(files, identities, order)) return *failure;
  ShardSet set{.grid = identities.front().grid, .files = {}, .identities = {}};
  for (std::size_t i : order) {
    if (auto failure = check_size(files[i], identities[i])) return *failure;
    set.files.push_back(files[i]);
    set.identities.push_back(identities[i]);
  }
  return set;
}

Result<BasinMap, Error> merge_shards(const ShardSet& set, StagedFile* csv) {
  const std::string header = basin_csv_header() + '\n';
  for (std::size_t k = 0; k < set.files.size(); ++k) {
    if (set.identities[k].bytes < header.size()) {
      return bad_input(name(set.files[k]) + ": " + std::to_string(set.identities[k].bytes) +
                       " bytes cannot hold a basin CSV's header");
    }
  }
  if (csv) {
    if (auto error = csv->write_at(0, header)) return *error;
  }
  const auto cells = static_cast<std::size_t>(set.grid) * static_cast<std::size_t>(set.grid);
  BasinMap map{.grid = set.grid, .cells = std::vector<BasinCell>(cells)};
  std::vector<std::uint64_t> offsets{header.size()};
  for (const ShardIdentity& identity : set.identities) {
    offsets.push_back(offsets.back() + identity.bytes - header.size());
  }
  std::vector<std::optional<Error>> failures(set.files.size());
  for_each_index(set.files.size(), 0, [&](std::size_t k) {
    const IndexRange range = shard_range(cells, set.identities[k].shard);
    failures[k] =
        merge_shard(set.files[k], set.identities[k],
                    std::span(map.cells).subspan(range.begin, range.size()), csv, offsets[k]);
  });
  for (std::optional<Error>& failure : failures) {
    if (failure) return *std::move(failure);
  }
  return map;
}

}  // namespace apfield
