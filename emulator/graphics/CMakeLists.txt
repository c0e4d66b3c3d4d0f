# The 2250 graphics library among the supervisor's services: graphic data sets built in core,
# loaded into the 2250's buffer by channel programs (emulator/graphics/display_library.h).
m44_library(m44_graphics SOURCES display_library.cpp screen_pen.cpp
  DEPENDS m44_supervisor m44_display_2250 m44_text m44_hfp)
