# Writes RESULTS/index.html: every snapshot comparison with its metric, tolerance and verdict, and
# expected | actual | diff images for failures. Plain HTML and CSS: it opens offline, no scripts.
file(GLOB results LIST_DIRECTORIES true "${RESULTS}/*")
list(SORT results)
set(rows "")
set(failures "")
set(passes "")
set(count 0)
set(failed 0)
foreach(dir IN LISTS results)
  if(NOT EXISTS "${dir}/compare.json")
    continue()
  endif()
  math(EXPR count "${count} + 1")
  get_filename_component(name "${dir}" NAME)
  file(READ "${dir}/compare.json" json)
  string(JSON verdict ERROR_VARIABLE no_verdict GET "${json}" verdict)
  string(JSON rms ERROR_VARIABLE no_rms GET "${json}" rms)
  string(JSON pixels ERROR_VARIABLE no_pixels GET "${json}" diff_pixels)
  string(JSON ratio ERROR_VARIABLE no_ratio GET "${json}" diff_ratio)
  string(JSON tolerance ERROR_VARIABLE no_tolerance GET "${json}" tolerance rms)
  string(JSON max_pixels ERROR_VARIABLE no_max GET "${json}" tolerance max_diff_pixels)
  string(JSON error ERROR_VARIABLE no_error GET "${json}" error)
  if(no_rms)
    set(rms "-")
    set(pixels "-")
    set(ratio "-")
    set(tolerance "-")
    set(max_pixels "-")
  endif()
  if(no_error)
    set(error "")
  endif()
  # CMake has no number formatting: cut the digits a reader does not need.
  string(REGEX REPLACE "^([0-9]+\\.[0-9][0-9][0-9]).*" "\\1" rms "${rms}")
  string(REGEX REPLACE "^(0\\.0*[1-9][0-9]?[0-9]?)[0-9]*$" "\\1" ratio "${ratio}")
  set(simulation "not checked")
  if(EXISTS "${dir}/simulation.txt")
    file(READ "${dir}/simulation.txt" simulation)
  endif()
  if(verdict STREQUAL "pass" AND NOT simulation MATCHES "^changed")
    if(EXISTS "${dir}/diff.png")
      string(APPEND passes
        "<details id=\"${name}\"><summary>${name}: pass</summary><figure>"
        "<img src=\"${name}/diff.png\" alt=\"expected, actual and difference\" loading=\"lazy\">"
        "<figcaption>expected | actual | difference</figcaption></figure></details>\n")
    endif()
  else()
    math(EXPR failed "${failed} + 1")
    string(APPEND failures
      "<section id=\"${name}\"><h2>${name}: ${verdict}</h2><p>${error} Simulation: ${simulation}.</p>"
      "<figure><img src=\"${name}/diff.png\" alt=\"expected, actual and difference\">"
      "<figcaption>expected | actual | difference (red: changed, yellow: anti-aliasing, grey: "
      "unchanged). Full size: <a href=\"${name}/expected.png\">expected</a>, "
      "<a href=\"${name}/actual.png\">actual</a>.</figcaption></figure></section>\n")
  endif()
  string(APPEND rows
    "<tr class=\"${verdict}\"><td><a href=\"#${name}\">${name}</a></td><td>${verdict}</td><td>${rms}</td><td>${tolerance}</td>"
    "<td>${pixels}</td><td>${max_pixels}</td><td>${ratio}</td><td>${simulation}</td></tr>\n")
endforeach()
file(WRITE "${RESULTS}/index.html" "<!DOCTYPE html>
<html lang=\"en\"><head><meta charset=\"utf-8\">
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">
<title>apfield snapshot report</title>
<style>
body { font-family: \"DejaVu Sans\", sans-serif; margin: 2rem auto; max-width: 90rem; padding: 0 1rem; color: #222; }
table { border-collapse: collapse; } th, td { border: 1px solid #ccc; padding: 0.25rem 0.6rem; text-align: right; }
td:first-child, th:first-child { text-align: left; }
tr.fail td:nth-child(2), tr.error td:nth-child(2) { color: #b21f1f; font-weight: bold; }
tr.pass td:nth-child(2) { color: #1a7f1a; }
figure { margin: 0.5rem 0 2rem; } figure img { max-width: 100%; border: 1px solid #ddd; }
</style></head><body>
<h1>Snapshot report</h1>
<p>${count} comparisons, ${failed} failed. Metrics: RMS over RGB (0-255, matplotlib's), pixels beyond
pixelmatch's colour threshold 0.1 with anti-aliased edge pixels not counted.</p>
<table><tr><th>figure</th><th>verdict</th><th>RMS</th><th>RMS tolerance</th><th>differing px</th><th>allowed px</th><th>fraction</th><th>simulation</th></tr>
${rows}</table>
${failures}
<h2>Passing comparisons</h2>
${passes}
</body></html>
")
message(STATUS "snapshot report: ${RESULTS}/index.html (${count} comparisons, ${failed} failed)")
