# System/360 hexadecimal floating point (Principles of Operation, A22-6821): conversions, the
# instructions on bit images, the charged REAL*4/REAL*8 unit and the FORTRAN IV library.
m44_library(m44_hfp SOURCES hfp.cpp hfp_arith.cpp real4.cpp fortran_library.cpp short_clip.cpp
  DEPENDS m44_core m44_cpu)
