# m44_window: the live 2250 window (GLFW 3.3 X11, OpenGL 2.1 compatibility), showing the
# software phosphor raster of m44_raster. See docs/display-rendering.md.

find_package(OpenGL REQUIRED)
find_package(glfw3 3.3 CONFIG REQUIRED)

m44_library(m44_window SOURCES display_window.cpp DEPENDS m44_raster
  PRIVATE_DEPENDS glfw OpenGL::GL)
