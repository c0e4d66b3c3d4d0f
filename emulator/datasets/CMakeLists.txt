# The supervisor's dataset services: the OS/360 volume code (emulator/dasd) run online, every
# transfer a channel program to a 2314 drive.
m44_library(m44_datasets
  SOURCES channel_volume_store.cpp dataset_services.cpp pack_segment_library.cpp
  DEPENDS m44_dasd m44_supervisor m44_disk_2314)
