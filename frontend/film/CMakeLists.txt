# m44_film: the CalComp 835's film as image files (OpenImageIO through m44_image), contact
# sheets and an ffmpeg MP4. See docs/plotter-835.md.

add_library(m44_film STATIC film_writer.cpp)
target_include_directories(m44_film PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(m44_film PUBLIC cxx_std_20)
target_link_libraries(m44_film PUBLIC m44_image m44_raster m44_plotter_835)
