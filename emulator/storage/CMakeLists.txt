# Main storage: 32K-256K bytes, big-endian, alignment, protection keys (A22-6821).
m44_library(m44_storage SOURCES core_storage.cpp DEPENDS m44_core)
