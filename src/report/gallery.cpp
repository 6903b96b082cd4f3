#include "gallery.h"

#include <algorithm>

#include "sections.h"

#include "apfield/figure/ticks.h"

namespace apfield::detail {
namespace {

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", sans-serif; margin: 2rem auto; max-width: 70rem;
       color: #222; padding: 0 1rem; }
h1 { font-size: 1.6rem; margin-bottom: 0.2rem; }
.lead { color: #555; margin-top: 0; }
nav ol { columns: 2; }
@media (max-width: 40rem) { nav ol { columns: 1; } body { margin: 1rem auto; } }
.metrics { overflow-x: auto; }
figure { margin: 2.5rem 0; padding-bottom: 1.5rem; border-bottom: 1px solid #ddd; }
figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { margin: 0.6rem 0; line-height: 1.4; }
details.animation summary { cursor: pointer; color: #0a3d8c; margin: 0.4rem 0; }
.parameters { color: #555; font-size: 0.9rem; }
table { border-collapse: collapse; font-size: 0.9rem; margin: 0.5rem 0; }
th, td { border: 1px solid #ccc; padding: 0.25rem 0.6rem; text-align: right; }
th:first-child, td:first-child { text-align: left; }
.reached { color: #1a7f1a; font-weight: bold; }
.stalled, .collided, .diverged { color: #b21f1f; font-weight: bold; }
.max_steps, .oscillating { color: #a36200; font-weight: bold; }
.files { font-size: 0.9rem; }
code { font-size: 0.85rem; }
)";

std::string metrics_row(const RunRecord& run) {
  const RunMetrics& m = run.metrics;
  std::string clearance;
  for (double c : m.min_clearance) clearance += (clearance.empty() ? "" : ", ") + format_tick(c, 3);
  const std::string outcome(to_string(run.outcome));
  return "<tr><td>" + escape_html(run.label.empty() ? "the run" : run.label) + "</td><td class=\"" +
         outcome + "\">" + outcome + "</td><td>" + format_tick(run.outcome_time, 2) + "</td><td>" +
         format_tick(m.final_distance, 3) + "</td><td>" +
         (m.time_to_reach ? format_tick(*m.time_to_reach, 2) : "never") + "</td><td>" +
         (m.time_to_settle ? format_tick(*m.time_to_settle, 2) : "–") + "</td><td>" +
         (clearance.empty() ? "none" : clearance) + "</td><td>" + format_tick(m.path_length, 3) +
         "</td><td>" + format_tick(m.revolutions, 2) + "</td></tr>\n";
}

/// The most runs a figure's table lists; a large sweep's runs are all in its CSV file.
constexpr std::size_t kMaxGalleryRuns = 30;

std::string figure_section(const ReportEntry& entry) {
  const RenderedScenario& figure = entry.figure;
  std::string image;
  std::string links;
  const WrittenFile* animation = nullptr;
  for (const WrittenFile& file : entry.files) {
    const std::string name = file.path.filename().string();
    if (image.empty() && file.path.extension() == ".png") image = name;
    if (animation == nullptr && file.path.extension() == ".gif") animation = &file;
    links += " <a href=\"" + escape_html(name) + "\">" + escape_html(name) + "</a>";
  }
  if (image.empty() && !entry.files.empty()) image = entry.files.front().path.filename().string();
  std::string html = "<figure id=\"" + escape_html(figure.stem) + "\">\n<h3>" +
                     escape_html(figure.title) + "</h3>\n";
  html += "<img src=\"" + escape_html(image) + "\" alt=\"" + escape_html(figure.title) + "\">\n";
  if (animation != nullptr) {
    // Folded away and loaded only when opened: a page of moving figures would be hard to read.
    const std::string name = animation->path.filename().string();
    html += "<details class=\"animation\"><summary>Watch the run (animated GIF, " +
            format_tick(static_cast<double>(animation->size) / 1e6, 2) +
            " MB)</summary>\n<img src=\"" + escape_html(name) + "\" loading=\"lazy\" alt=\"" +
            escape_html("Animation: " + figure.title) + "\">\n</details>\n";
  }
  html += "<figcaption>" + escape_html(figure.caption) + "</figcaption>\n";
  if (!figure.parameters.empty()) {
    html += "<p class=\"parameters\">" + escape_html(figure.parameters) + "</p>\n";
  }
  for (const std::string& note : figure.notes) html += "<p>" + escape_html(note) + "</p>\n";
  if (!figure.runs.empty()) {
    html +=
        "<div class=\"metrics\"><table>\n<tr><th>run</th><th>outcome</th><th>from t [s]</th>"
        "<th>final distance [m]</th><th>first within tolerance [s]</th><th>settled at "
        "[s]</th><th>min "
        "clearance [m]</th><th>path length [m]</th><th>turns around the goal</th></tr>\n";
    const std::size_t shown = std::min(figure.runs.size(), kMaxGalleryRuns);
    for (std::size_t r = 0; r < shown; ++r) html += metrics_row(figure.runs[r]);
    html += "</table></div>\n";
    if (shown < figure.runs.size()) {
      html += "<p>… and " + std::to_string(figure.runs.size() - shown) +
              " more runs in the CSV file.</p>\n";
    }
  }
  html += "<p class=\"files\">Scenario <code>" +
          escape_html(figure.scenario_file.filename().string()) + "</code> (SHA-256 <code>" +
          figure.scenario_sha256.substr(0, 12) + "…</code>). Files:" + links + "</p>\n</figure>\n";
  return html;
}

}  // namespace

std::string escape_html(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string gallery_html(const std::vector<ReportEntry>& entries) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>apfield figure set</title>\n<style>" +
      std::string(kStyle) + "</style>\n</head>\n<body>\n";
  html +=
      "<h1>apfield figure set</h1>\n<p class=\"lead\">" + std::to_string(entries.size()) +
      " figures: the reference lab report's Figures 1–10 and studies, and the basin maps, sweeps "
      "and 3D views that go beyond it, each simulated from its scenario file. "
      "<a href=\"report.pdf\">All figures as one PDF</a> · "
      "<a href=\"manifest.json\">manifest</a></p>\n<nav><ol>\n";
  for (const ReportEntry& entry : entries) {
    html += "<li><a href=\"#" + escape_html(entry.figure.stem) + "\">" +
            escape_html(entry.figure.title) + "</a></li>\n";
  }
  html += "</ol></nav>\n";
  int section = -1;
  for (const ReportEntry& entry : entries) {
    const ReportSection here = report_section(entry.figure.stem);
    if (here.rank != section) {
      html += "<h2 class=\"section\">" + escape_html(std::string(here.heading)) + "</h2>\n";
      section = here.rank;
    }
    html += figure_section(entry);
  }
  return html + "</body>\n</html>\n";
}

}  // namespace apfield::detail
