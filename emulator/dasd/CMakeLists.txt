# The OS/360 volume layer on 2314 packs: DSCBs and VOL1, the VTOC and space, sequential and
# partitioned datasets over a record-level VolumeStore, and the strict pack checker. See
# docs/volumes-2314.md.
m44_library(m44_dasd
  SOURCES dscb.cpp image_volume_store.cpp volume.cpp volume_data.cpp pack_checker.cpp
  DEPENDS m44_disk_2314 m44_text)
