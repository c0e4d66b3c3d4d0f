# The front end: the m44 command line, and the pictures of what the devices show.
#
# The face of the 2250 as pictures: the rasteriser (no OpenImageIO), image files (the one
# library that links OpenImageIO), the GLFW window, and the 835's film as images.
add_subdirectory(raster)
add_subdirectory(image)
add_subdirectory(window)
add_subdirectory(film)

m44_library(m44_cli
  SOURCES options.cpp dispatch.cpp cmd_list.cpp cmd_config.cpp cmd_deck.cpp cmd_tape.cpp cmd_pack.cpp
  DEPENDS m44_jobs m44_tapes m44_tape_labels m44_dasd m44_animsys)

# `m44 display` draws the face, so it is the one part of the command line that links the image
# and window libraries (and with them OpenImageIO and GLFW).
m44_library(m44_cli_display SOURCES cmd_display.cpp cmd_display_view.cpp
  DEPENDS m44_cli m44_display_2250 m44_image m44_window)

# `m44 plot` writes film as images, so it too links the image library.
m44_library(m44_cli_plot SOURCES cmd_plot.cpp DEPENDS m44_cli m44_film m44_plotter_835)

# `m44 lib` is the librarian's view of the animation libraries, so it links the animation
# system's data layer.
m44_library(m44_cli_lib
  SOURCES cmd_lib.cpp cmd_lib_dump.cpp cmd_lib_tables.cpp cmd_lib_load.cpp lib/core_map_view.cpp
  DEPENDS m44_cli m44_animsys m44_image m44_raster)

# `m44 run`, the main job: the motion job of animsys with its faces, film and core maps as images.
m44_library(m44_cli_run SOURCES cmd_run.cpp DEPENDS m44_cli_lib m44_film m44_window m44_image)

# `m44 play`: the buffer loads a main job kept on the pack, played on the 2250 (and the window).
m44_library(m44_cli_play SOURCES cmd_play.cpp DEPENDS m44_cli_lib m44_window)

# `m44 scene`: a scene's frames through its camera on the 2250, and their faces as images.
m44_library(m44_cli_scene SOURCES cmd_scene.cpp DEPENDS m44_cli_lib m44_image m44_raster)

# `m44 study overlays`: the main job at every overlay area, its table and its chart (SVG text).
m44_library(m44_cli_study SOURCES cmd_study.cpp study_chart.cpp DEPENDS m44_cli m44_animsys)

m44_program(m44 SOURCES m44_main.cpp
  DEPENDS m44_cli m44_cli_display m44_cli_plot m44_cli_lib m44_cli_run m44_cli_play m44_cli_scene m44_cli_study)
