# One figure's SVG as an editor and a reader would see it. Inputs: XMLLINT, RSVG_CONVERT, APFIELD,
# SVG, PNG (the figure's Cairo PNG at 100 dpi), TEXTS (labels the SVG must hold as <text>,
# separated by "|"), TOLERANCE (largest RMS, 0-255), MAX_DIFF_RATIO (largest fraction of
# differing pixels), RESULTS (a folder for the rasterised SVG and the diff).
# 1. It parses as XML (libxml2's xmllint), and each label is the content of a <text> element.
execute_process(COMMAND ${XMLLINT} --xpath "//*[local-name()='text']/text()" ${SVG}
                OUTPUT_VARIABLE texts RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "xmllint finds no <text> element in ${SVG}, or cannot read it")
endif()
string(REPLACE "|" ";" expected "${TEXTS}")
foreach(label IN LISTS expected)
  string(FIND "${texts}" "${label}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "no <text> holds \"${label}\" in ${SVG}; the texts are:\n${texts}")
  endif()
endforeach()
# 2. No glyph outlines: Cairo draws text as <symbol>s of glyph paths placed with <use>.
execute_process(COMMAND ${XMLLINT} --xpath
                        "count(//*[local-name()='symbol' or local-name()='use'])" ${SVG}
                OUTPUT_VARIABLE outlines)
if(NOT outlines EQUAL 0)
  message(FATAL_ERROR "${SVG} draws ${outlines} glyph outlines (<symbol>/<use>)")
endif()
# 3. Rasterised by librsvg at the PNG's resolution, it looks like Cairo's PNG: RMS and the
#    fraction of differing pixels (pixelmatch's threshold 0.1, anti-aliasing not counted).
#    The PNG's size is read from its IHDR and given to rsvg-convert: a page whose side is not a
#    whole number of pixels is rounded by Cairo to the nearest pixel and by librsvg upwards.
file(MAKE_DIRECTORY ${RESULTS})
get_filename_component(name ${SVG} NAME_WE)
file(READ ${PNG} header OFFSET 16 LIMIT 8 HEX)
string(SUBSTRING "${header}" 0 8 width_hex)
string(SUBSTRING "${header}" 8 8 height_hex)
math(EXPR width "0x${width_hex}")
math(EXPR height "0x${height_hex}")
execute_process(COMMAND ${RSVG_CONVERT} --width ${width} --height ${height} --format png
                        --output ${RESULTS}/${name}.svg.png ${SVG}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "rsvg-convert cannot rasterise ${SVG}")
endif()
execute_process(COMMAND ${APFIELD} compare ${PNG} ${RESULTS}/${name}.svg.png --name ${name}
                        --tolerance ${TOLERANCE} --max-diff-pixels 1000000000
                        --max-diff-ratio ${MAX_DIFF_RATIO} --diff ${RESULTS}/${name}.diff.png
                OUTPUT_VARIABLE line RESULT_VARIABLE status OUTPUT_STRIP_TRAILING_WHITESPACE)
message(STATUS "${line}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the rasterised SVG differs from the PNG: ${line} (see ${RESULTS})")
endif()
