# The IBM 2250 Display Unit Model 1 (docs/display-2250.md). It sees the machine only through the
# channel's Subchannel interface (emulator/channel/io_device.h) and hands pictures out as
# stroke lists (display_2250_types.h).
m44_library(m44_display_2250
  SOURCES display_2250.cpp display_2250_orders.cpp display_2250_font.cpp display_2250_state.cpp
  DEPENDS m44_channel m44_text)
