# One snapshot test: the figure's simulation, then its drawing, each against what was accepted.
# Inputs: APFIELD, SCENARIO, NAME, SNAPSHOTS (the goldens' folder), RESULTS (this test's folder),
# TOLERANCE, MAX_DIFF_PIXELS, KEEP (write actual and diff images on pass too).
file(REMOVE_RECURSE "${RESULTS}")
file(MAKE_DIRECTORY "${RESULTS}")
set(golden "${SNAPSHOTS}/${NAME}.png")

# The simulation layer: the trajectory's CSV (shortest round-trip numbers) hashed.
execute_process(COMMAND "${APFIELD}" simulate "${SCENARIO}" --csv "${RESULTS}/trajectory.csv"
                OUTPUT_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NAME}: apfield simulate failed (exit ${status})")
endif()
file(SHA256 "${RESULTS}/trajectory.csv" trajectory)
file(STRINGS "${SNAPSHOTS}/trajectories.sha256" accepted REGEX " ${NAME}$")
string(REGEX REPLACE " .*" "" accepted "${accepted}")
set(simulation_changed FALSE)
if(NOT trajectory STREQUAL accepted)
  set(simulation_changed TRUE)
  file(WRITE "${RESULTS}/simulation.txt" "changed: trajectory SHA-256 ${trajectory}, accepted ${accepted}")
else()
  file(WRITE "${RESULTS}/simulation.txt" "unchanged")
endif()

# The drawing layer: the figure's PNG against the golden.
execute_process(COMMAND "${APFIELD}" render "${SCENARIO}" --out "${RESULTS}" --format png
                OUTPUT_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NAME}: apfield render failed (exit ${status})")
endif()
get_filename_component(stem "${SCENARIO}" NAME_WE)
file(RENAME "${RESULTS}/${stem}.png" "${RESULTS}/actual.png")
if(NOT EXISTS "${golden}")
  file(WRITE "${RESULTS}/compare.json"
       "{\"name\": \"${NAME}\", \"verdict\": \"error\", \"error\": \"no golden image\"}\n")
  message(FATAL_ERROR "${NAME}: no golden image ${golden}; run scripts/update-snapshots")
endif()
execute_process(
  COMMAND "${APFIELD}" compare "${golden}" "${RESULTS}/actual.png" --name "${NAME}"
          --tolerance ${TOLERANCE} --max-diff-pixels ${MAX_DIFF_PIXELS}
          --diff "${RESULTS}/diff.png" --json
  OUTPUT_FILE "${RESULTS}/compare.json" RESULT_VARIABLE image_status)
execute_process(
  COMMAND "${APFIELD}" compare "${golden}" "${RESULTS}/actual.png" --name "${NAME}"
          --tolerance ${TOLERANCE} --max-diff-pixels ${MAX_DIFF_PIXELS}
  OUTPUT_VARIABLE line OUTPUT_STRIP_TRAILING_WHITESPACE)
message(STATUS "${line}")

if(image_status EQUAL 0 AND NOT simulation_changed)
  if(NOT KEEP)
    file(REMOVE "${RESULTS}/actual.png" "${RESULTS}/diff.png" "${RESULTS}/trajectory.csv")
  else()
    file(COPY_FILE "${golden}" "${RESULTS}/expected.png")
  endif()
  return()
endif()
file(COPY_FILE "${golden}" "${RESULTS}/expected.png")
set(why "")
if(simulation_changed)
  string(APPEND why "the simulation changed: trajectory SHA-256 ${trajectory}, accepted "
         "${accepted}; ")
endif()
if(NOT image_status EQUAL 0)
  string(APPEND why "the drawing differs: ${line}; ")
endif()
message(FATAL_ERROR "${NAME}: ${why}expected, actual and diff images are in ${RESULTS}. "
                    "If the change is intended, run scripts/update-snapshots.")
