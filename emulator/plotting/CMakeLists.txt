# The plotting library among the supervisor's services: CalComp's calls building 835 plot
# records in core and shipping them by channel programs (docs/plotter-835.md).
m44_library(m44_plotting SOURCES calcomp_library.cpp symbol_font.cpp
  DEPENDS m44_supervisor m44_plotter_835 m44_tape_2400 m44_hfp)
