# The unit-record devices of the installation: 2540 card reader and 1403 printer (on the 2821
# control unit) and the 1052-7 console typewriter. They see the machine only through the
# channel's Subchannel interface (emulator/channel/io_device.h).
m44_library(m44_devices
  SOURCES common/sense.cpp common/image_lock.cpp reader_2540/card_reader_2540.cpp printer_1403/printer_1403.cpp
          console_1052/console_1052.cpp
  DEPENDS m44_channel m44_text)

# The devices on the high-speed multiplexors, one folder (and library) each.
add_subdirectory(disk_2314)
add_subdirectory(tape_2400)
add_subdirectory(display_2250)
add_subdirectory(plotter_835)
