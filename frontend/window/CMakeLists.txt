# m44_window: the live 2250 window (GLFW 3.3 X11, OpenGL 2.1 compatibility), showing the
# software phosphor raster of m44_raster. See docs/display-rendering.md.

find_package(OpenGL REQUIRED)
find_package(glfw3 3.3 CONFIG REQUIRED)

add_library(m44_window STATIC display_window.cpp)
target_include_directories(m44_window PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(m44_window PUBLIC cxx_std_20)
target_link_libraries(m44_window PUBLIC m44_raster PRIVATE glfw OpenGL::GL)
