# IBM standard tape labels (OS/360 data management's label records, GC28-6680) and the labelled
# layout of a 2400-series volume, read and written on an AWSTAPE image by the host tools.
m44_library(m44_tape_labels SOURCES tape_labels.cpp DEPENDS m44_tape_2400 m44_text m44_core)
