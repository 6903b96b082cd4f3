# The PDF's text is selectable: pdftotext (poppler) reads back each of TEXTS ("|"-separated) from
# PDF, as a reader's search or copy would.
execute_process(COMMAND ${PDFTOTEXT} ${PDF} - OUTPUT_VARIABLE text RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pdftotext failed on ${PDF}")
endif()
string(REPLACE "|" ";" expected "${TEXTS}")
foreach(label IN LISTS expected)
  string(FIND "${text}" "${label}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "pdftotext does not find \"${label}\" in ${PDF}; it reads:\n${text}")
  endif()
endforeach()
