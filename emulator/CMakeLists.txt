# The machine core (core, storage, HFP, text, channels, the CPU cost model), the system services
# (supervisor, services, dasd, tape labels, datasets, graphics, plotting), the installation and
# the list job. docs/architecture.md gives the layers.
add_subdirectory(core)
add_subdirectory(storage)
add_subdirectory(hfp)
add_subdirectory(text)
add_subdirectory(channel)
add_subdirectory(cpu)
add_subdirectory(supervisor)
add_subdirectory(services)
add_subdirectory(plotting)
add_subdirectory(graphics)
add_subdirectory(dasd)
add_subdirectory(tape_labels)
add_subdirectory(datasets)
add_subdirectory(machine)
add_subdirectory(jobs)
