# System/360 hexadecimal floating-point conversions (Principles of Operation, A22-6821).
m44_library(m44_hfp SOURCES hfp.cpp DEPENDS m44_core)
