# The sensor core's sources, shared by the host library (CMakeLists.txt here)
# and the AVR image (firmware/avr/sensor): the very same files on both.
#
# The IR lookup tables (ir_tables.c) are not listed: they are generated at
# build time by the host program built from RONNY_FW_SENSOR_GENERATOR_SOURCES
# (see CMakeLists.txt here), and the AVR build gets the generated file's path.
set(RONNY_FW_SENSOR_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/sensor_unit.c
    ${CMAKE_CURRENT_LIST_DIR}/sensor_calibration.c
    ${CMAKE_CURRENT_LIST_DIR}/adc_rounds.c
    ${CMAKE_CURRENT_LIST_DIR}/ir_distance.c
    ${CMAKE_CURRENT_LIST_DIR}/ir_filter.c
    ${CMAKE_CURRENT_LIST_DIR}/quadrature.c
    ${CMAKE_CURRENT_LIST_DIR}/odometry.c
    ${CMAKE_CURRENT_LIST_DIR}/reflectance.c)
set(RONNY_FW_SENSOR_GENERATOR_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/ir_table_generator.c)
set(RONNY_FW_SENSOR_POLYNOMIAL_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/ir_polynomial.c)
