# m44_raster: stroke lists to pictures of the 2250's face (software; no OpenImageIO, GLFW or
# GL), the function keyboard panel, and the stroke-list text format. See
# docs/display-rendering.md.

add_library(m44_raster STATIC
  phosphor_raster.cpp
  panel_draw.cpp
  function_keyboard.cpp
  stroke_text.cpp
  core_map_draw.cpp)
target_include_directories(m44_raster PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(m44_raster PUBLIC cxx_std_20)
