# The IBM 2314 Direct Access Storage Facility: the drives, their control unit, and pack images in
# Hercules' uncompressed CKD format. Sees the machine only through the channel's Subchannel
# interface (emulator/channel/io_device.h); see docs/disk-2314.md.
m44_library(m44_disk_2314 SOURCES ckd_image.cpp disk_2314.cpp disk_2314_ccw.cpp
  DEPENDS m44_channel)
