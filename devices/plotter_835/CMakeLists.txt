# The CalComp 835 microfilm plotter (reconstructed; docs/plotter-835.md): its plot records, the
# film it exposes, the on-line device on a channel and the off-line controller that reads a
# plot tape. It sees the machine only through the channel's Subchannel interface.
m44_library(m44_plotter_835
  SOURCES plot_records.cpp film.cpp calcomp_835.cpp plot_controller.cpp
  DEPENDS m44_channel m44_tape_2400
  PRIVATE_DEPENDS m44_devices)
