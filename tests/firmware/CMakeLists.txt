# Host tests of the firmware: tests/firmware/<folder> tests firmware/core/<folder>
# (executable firmware_<folder>_tests, ctest names "fw_<folder>."), and
# tests/firmware/avr checks the AVR images themselves.
add_subdirectory(bus)
add_subdirectory(control)
add_subdirectory(sensor)
add_subdirectory(comm)
add_subdirectory(avr)
