# The Model 44's multiplexor channels: CCW, CAW, CSW, chaining; the Subchannel/IoDevice boundary.
m44_library(m44_channel SOURCES channel.cpp unit_status.cpp DEPENDS m44_core m44_storage)
