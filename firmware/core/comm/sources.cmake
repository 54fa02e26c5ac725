# The comm core's sources, shared by the host library (CMakeLists.txt here)
# and the AVR image (firmware/avr/comm): the very same files on both.
set(RONNY_FW_COMM_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/comm_unit.c
    ${CMAKE_CURRENT_LIST_DIR}/pc_frame_reader.c
    ${CMAKE_CURRENT_LIST_DIR}/relay.c
    ${CMAKE_CURRENT_LIST_DIR}/sound_player.c
    ${CMAKE_CURRENT_LIST_DIR}/sound_tunes.c)
