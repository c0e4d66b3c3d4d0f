# EBCDIC code page 037 <-> Latin-1 / UTF-8 conversion; the 80-column card image.
m44_library(m44_text SOURCES ebcdic.cpp)
