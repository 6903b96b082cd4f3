# cmake -DAPFIELD=EXE -DHELP2MAN=EXE -DVERSION=X.Y.Z [-DSOURCE_DATE=EPOCH] -DSUBCOMMANDS=a;b
#       -DOUT_DIR=DIR -P this:
# DIR/apfield.1 and DIR/apfield-SUB.1 for each subcommand, by help2man from the --help text, dated
# SOURCE_DATE when given (help2man reads SOURCE_DATE_EPOCH).
# help2man names a page after the program it runs, so each subcommand is run through a one-line
# wrapper called apfield-SUB; the page's one-line description is the first line of --help.
file(MAKE_DIRECTORY ${OUT_DIR})
if(NOT SOURCE_DATE STREQUAL "")
  set(ENV{SOURCE_DATE_EPOCH} ${SOURCE_DATE})
endif()
set(wrapper_dir ${OUT_DIR}/../help2man)
file(MAKE_DIRECTORY ${wrapper_dir})

# first_help_line(VAR ARGS...): the first line of `apfield ARGS --help`, without its full stop
# and with a lower-case first letter, as man pages' NAME lines are.
function(first_help_line var)
  execute_process(COMMAND ${APFIELD} ${ARGN} --help OUTPUT_VARIABLE help
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "apfield ${ARGN} --help failed (${status})")
  endif()
  string(REGEX MATCH "^[^\n]*" line "${help}")
  string(REGEX REPLACE "^apfield: " "" line "${line}")
  string(REGEX REPLACE "\\.$" "" line "${line}")
  string(SUBSTRING "${line}" 0 1 first)
  string(SUBSTRING "${line}" 1 -1 rest)
  string(TOLOWER "${first}" first)
  set(${var} "${first}${rest}" PARENT_SCOPE)
endfunction()

# help2man(PROGRAM NAME PAGE): the man page of PROGRAM, described as NAME.
function(help2man program name page)
  execute_process(COMMAND ${HELP2MAN} --no-info --version-string=${VERSION} --name=${name}
                          --include=${see_also} --output=${page} ${program}
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "help2man ${program} failed (${status})")
  endif()
endfunction()

set(see_also ${wrapper_dir}/see_also.h2m)
set(references "")
foreach(subcommand IN LISTS SUBCOMMANDS)
  list(APPEND references "\\fBapfield-${subcommand}\\fR(1)")
endforeach()
list(JOIN references ", " references)
file(WRITE ${see_also} "[SEE ALSO]\n\\fBapfield\\fR(1), ${references}\n")

first_help_line(name)
help2man(${APFIELD} "${name}" ${OUT_DIR}/apfield.1)
foreach(subcommand IN LISTS SUBCOMMANDS)
  set(wrapper ${wrapper_dir}/apfield-${subcommand})
  file(WRITE ${wrapper} "#!/bin/sh\nexec '${APFIELD}' ${subcommand} \"$@\"\n")
  file(CHMOD ${wrapper} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  first_help_line(name ${subcommand})
  help2man(${wrapper} "${name}" ${OUT_DIR}/apfield-${subcommand}.1)
endforeach()
