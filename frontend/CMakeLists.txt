add_library(m44_cli STATIC options.cpp dispatch.cpp cmd_list.cpp cmd_config.cpp cmd_deck.cpp
            cmd_tape.cpp cmd_pack.cpp)
target_link_libraries(m44_cli PUBLIC m44_jobs m44_tapes m44_tape_2400 m44_dasd)

# `m44 display` draws the face, so it is the one part of the command line that links the image
# and window libraries (and with them OpenImageIO and GLFW).
add_library(m44_cli_display STATIC cmd_display.cpp cmd_display_view.cpp)
target_link_libraries(m44_cli_display PUBLIC m44_cli m44_display_2250 m44_image m44_window)

# `m44 plot` writes film as images, so it too links the image library.
add_library(m44_cli_plot STATIC cmd_plot.cpp)
target_link_libraries(m44_cli_plot PUBLIC m44_cli m44_film m44_plotter_835)

# `m44 lib` is the librarian's view of the animation libraries, so it links the animation
# system's data layer.
add_library(m44_cli_lib STATIC cmd_lib.cpp cmd_lib_dump.cpp cmd_lib_tables.cpp cmd_lib_load.cpp
            lib/core_map_view.cpp)
target_link_libraries(m44_cli_lib PUBLIC m44_cli m44_animsys m44_image m44_raster)

add_executable(m44 m44_main.cpp)
target_link_libraries(m44 PRIVATE m44_cli m44_cli_display m44_cli_plot m44_cli_lib)

# The face of the 2250 as pictures: the rasteriser (no OpenImageIO), image files (the one
# library that links OpenImageIO), and the GLFW window.
add_subdirectory(raster)
add_subdirectory(image)
add_subdirectory(window)
add_subdirectory(film)

# `m44 run`, the main job: the motion job of animsys with its faces, film and core maps as images.
add_library(m44_cli_run STATIC cmd_run.cpp)
target_link_libraries(m44_cli_run PUBLIC m44_cli_lib m44_film m44_window m44_image)
target_link_libraries(m44 PRIVATE m44_cli_run)
