# Simulates every scenario in FIGURES_DIR with APFIELD, writing STEM.csv and STEM.json into OUT_DIR.
file(GLOB scenarios "${FIGURES_DIR}/*.yaml")
list(SORT scenarios)
file(MAKE_DIRECTORY "${OUT_DIR}")
foreach(scenario IN LISTS scenarios)
  get_filename_component(stem "${scenario}" NAME_WE)
  execute_process(
    COMMAND "${APFIELD}" simulate "${scenario}" --csv "${OUT_DIR}/${stem}.csv"
            --json "${OUT_DIR}/${stem}.json"
    RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "apfield simulate ${scenario} failed (exit ${status})")
  endif()
endforeach()
list(LENGTH scenarios count)
message(STATUS "Simulated ${count} scenarios into ${OUT_DIR}")
