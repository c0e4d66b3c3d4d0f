# m44_film: the CalComp 835's film as image files (OpenImageIO through m44_image), contact
# sheets and an ffmpeg MP4. See docs/plotter-835.md.

m44_library(m44_film SOURCES film_writer.cpp DEPENDS m44_image m44_raster m44_plotter_835)
