# The installation: owns and wires the machine room in one typed place; overlay segments on cards.
m44_library(m44_machine SOURCES installation.cpp card_segment_library.cpp
  DEPENDS m44_supervisor m44_services m44_datasets m44_devices m44_disk_2314 m44_tape_2400
          m44_display_2250 m44_plotter_835)
