# APFIELD_PYTHON: the Python module `apfield` (src/python/, pybind11), built by this build. AUTO
# builds it when pybind11, Python 3's headers and NumPy are found (Debian: pybind11-dev,
# python3-dev, python3-numpy) and says why not otherwise; ON fails the configure without them.
# Sets apfield_python_enabled.
set(APFIELD_PYTHON AUTO CACHE STRING "Build the Python module apfield: AUTO, ON or OFF")
set_property(CACHE APFIELD_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(NOT APFIELD_PYTHON MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "APFIELD_PYTHON is '${APFIELD_PYTHON}': give AUTO, ON or OFF")
endif()
set(apfield_python_enabled OFF)
if(APFIELD_PYTHON STREQUAL "OFF" OR APFIELD_CORE_ONLY)
  return()
endif()

# Debian's interpreter, the one python3-numpy and python3-pytest belong to, rather than whichever
# python3 comes first on PATH (a pyenv or virtualenv one without NumPy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT (Python3_FOUND AND pybind11_FOUND))
  set(missing "Python 3 with its headers and NumPy (python3-dev, python3-numpy)")
  if(Python3_FOUND)
    set(missing "pybind11 (pybind11-dev)")
  endif()
  if(APFIELD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "APFIELD_PYTHON is ON, but ${missing} was not found: scripts/setup "
                        "installs it, or configure with -DAPFIELD_PYTHON=OFF")
  endif()
  message(STATUS "Python module apfield: not built, ${missing} not found (scripts/setup)")
  return()
endif()
message(STATUS "Python module apfield: for ${Python3_EXECUTABLE} ${Python3_VERSION}")
set(apfield_python_enabled ON)

# Where `cmake --install` puts the module: Python's own site-packages folder relative to its
# prefix, so lib/python3/dist-packages for Debian's /usr/bin/python3 (the Debian package's path).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.prefix)"
                OUTPUT_VARIABLE apfield_python_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
file(RELATIVE_PATH apfield_site_packages "${apfield_python_prefix}" "${Python3_SITEARCH}")
set(APFIELD_PYTHON_INSTALL_DIR "${apfield_site_packages}" CACHE STRING
    "Folder under the install prefix the Python module goes into")

