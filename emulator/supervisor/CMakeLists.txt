# The resident control program: I/O requests, interruptions, the timer, overlays, the core map.
m44_library(m44_supervisor
  SOURCES supervisor.cpp channel_program.cpp overlay_supervisor.cpp overlay_structure.cpp
          core_map.cpp charged_core.cpp
  DEPENDS m44_channel m44_cpu m44_text)
