# `cpack -G DEB` (from the build folder): one Debian package of what `cmake --install` puts under
# /usr. Its Depends are what dpkg-shlibdeps finds the executable linked against (glibc and zlib
# while APFIELD_STATIC_DEPS links the rest in), plus what apfield opens by name at run time: the
# figures' font file, and OSMesa or EGL's Mesa driver for the 3D views (render3d dlopens them).
set(CPACK_PACKAGE_NAME apfield)
set(CPACK_PACKAGE_VENDOR apfield)
set(CPACK_PACKAGE_CONTACT "apfield maintainers <apfield@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libosmesa6 | libegl-mesa0")
# Building against the installed CMake package needs the headers of the layers' dependencies.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "libeigen3-dev, libyaml-cpp-dev, nlohmann-json3-dev, libcairo2-dev, libwebp-dev, libmd-dev")
# The Python module (lib/python3/dist-packages, when the build has one) makes its arrays with NumPy.
if(TARGET apfield_python)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-numpy")
endif()
include(CPack)
