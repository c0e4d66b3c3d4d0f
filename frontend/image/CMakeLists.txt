# m44_image: PNG/TIFF files of faces through OpenImageIO (the only target linking it), and
# image comparison for tests. See docs/display-rendering.md.
#
# OpenImageIO is found through pkg-config, not its CMake config: Debian 12's
# OpenImageIOTargets.cmake fails at configure time when openimageio-tools is not installed
# (imported executables such as /usr/bin/iconvert are missing) and, when it does load, names
# /usr/include/opencv4, which nothing installs (docs/display-rendering.md, "OpenImageIO on
# Debian 12"). The .pc file has neither problem.

find_package(PkgConfig REQUIRED)
pkg_check_modules(M44_OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)

m44_library(m44_image SOURCES image_file.cpp DEPENDS m44_raster
  PRIVATE_DEPENDS PkgConfig::M44_OIIO)
