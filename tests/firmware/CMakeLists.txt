# Tests of the firmware, folder by folder as firmware/ is: the portable cores
# on the host (core/<unit>), the AVR images themselves (avr), the simulator
# (sim) and the emulator (emu).
add_subdirectory(core/bus)
add_subdirectory(core/calibration)
add_subdirectory(core/control)
add_subdirectory(core/sensor)
add_subdirectory(core/comm)
add_subdirectory(avr)
add_subdirectory(sim)
add_subdirectory(emu)
