# The communication unit's image: 18.432 MHz (115200 baud without error).
include(${RONNY_FIRMWARE_DIR}/core/comm/sources.cmake)
ronny_avr_image(comm 18432000
  main.c
  ${RONNY_AVR_COMMON_DIR}/clock_timer2.c
  comm_buzzer.c
  ${RONNY_FW_COMM_SOURCES})
