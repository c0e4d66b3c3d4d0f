# Model 44 CPU cost model: per-instruction emulated times (docs/cost-model.md).
m44_library(m44_cpu SOURCES cost_model.cpp instruction_times.cpp DEPENDS m44_core)
