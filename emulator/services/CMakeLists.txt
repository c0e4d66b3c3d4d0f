# The system services a program on the installation may use (system_services.h): the
# supervisor, the overlay supervisor, the unit table, and the machine room's operator and meters
# named as what they are. The animation system sees the machine through these and nothing else.
m44_library(m44_services INTERFACE DEPENDS m44_supervisor m44_display_2250 m44_tape_2400 m44_text)
