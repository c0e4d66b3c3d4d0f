# The IBM 2401-6 magnetic tape unit (2400 series, on the 2803/2804 tape control) and its AWSTAPE
# reel images. It sees the machine only through the channel's Subchannel interface
# (emulator/channel/io_device.h).
m44_library(m44_tape_2400 SOURCES aws_tape.cpp tape_2400.cpp DEPENDS m44_channel m44_text)
