#pragma once

#include <string>
#include <string_view>

namespace apfield::detail {

/// A part of the figure set: its place in the gallery and report.pdf, and its heading.
struct ReportSection {
  int rank = 0;
  std::string_view heading;
  int order = 1;  ///< within the section, lower first; files of one order go by name
};

/// The section a scenario file belongs to, by the start of its name: the reference report's
/// sketches, figures and studies first (sketch, fig, study, potential), then its 3D views
/// (surface), the studies at scale (sweep, basin), the remedies beyond the lab (beyond), and the
/// runs on real occupancy maps (map). A sketch explains the geometry the figures use, so it opens
/// its section.
ReportSection report_section(std::string_view stem);

}  // namespace apfield::detail
