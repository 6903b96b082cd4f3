# What a user of an installed apfield relies on. Each test reads the finished build, so they run
# after it, in seconds (the embed example, one C++ file against the installed headers, takes the
# longest).
find_program(APFIELD_BASH bash REQUIRED)

add_test(NAME install.completion
         COMMAND ${APFIELD_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/completion/apfield.bash $<TARGET_FILE:apfield>)
# With the Python module, install.prefix imports it from the prefix's site-packages too.
set(python_site_packages "")
set(python_interpreter "")
if(apfield_python_enabled)
  set(python_site_packages ${APFIELD_PYTHON_INSTALL_DIR})
  set(python_interpreter ${Python3_EXECUTABLE})
endif()
add_test(NAME install.prefix
         COMMAND ${APFIELD_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}"
                 "${CMAKE_EXE_LINKER_FLAGS}" "${python_site_packages}" "${python_interpreter}")
add_test(NAME install.deb
         COMMAND ${APFIELD_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install.completion install.prefix install.deb PROPERTIES LABELS install
                     TIMEOUT 180)
