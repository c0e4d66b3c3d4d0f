# m44_raster: stroke lists to pictures of the 2250's face (software; no OpenImageIO, GLFW or
# GL), the function keyboard panel, and the stroke-list text format. See
# docs/display-rendering.md.
m44_library(m44_raster
  SOURCES phosphor_raster.cpp panel_draw.cpp function_keyboard.cpp stroke_text.cpp
          core_map_draw.cpp
  DEPENDS m44_core)
