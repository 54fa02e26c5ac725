# The control unit's image: 20 MHz.
include(${RONNY_FIRMWARE_DIR}/core/control/sources.cmake)
ronny_avr_image(control 20000000
  main.c
  ${RONNY_AVR_COMMON_DIR}/clock.c
  control_hardware.c
  motor_outputs.c
  ${RONNY_FW_CONTROL_SOURCES})
