# The protocol library's sources, listed once for every build that compiles
# them: this folder's libraries (CMakeLists.txt here), the AVR images
# (firmware/avr, given RONNY_PROTOCOL_C_SOURCES) and the fuzz targets
# (tests/fuzz/project). A new file is added here and reaches them all.
set(RONNY_PROTOCOL_C_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/ronny_header.c
    ${CMAKE_CURRENT_LIST_DIR}/ronny_table.c
    ${CMAKE_CURRENT_LIST_DIR}/ronny_names.c
    ${CMAKE_CURRENT_LIST_DIR}/ronny_codec.c
    ${CMAKE_CURRENT_LIST_DIR}/ronny_pack_functions.c
    ${CMAKE_CURRENT_LIST_DIR}/ronny_decoder_plain.c
    ${CMAKE_CURRENT_LIST_DIR}/ronny_decoder.c)
# The C++ face (typed messages, JSON) of ronny_protocol_cpp.
set(RONNY_PROTOCOL_CPP_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/ronny_message.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ronny_message_json.cpp)
