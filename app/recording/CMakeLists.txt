# Session recordings: the file format, its writer and reader (no Qt), and the
# decoding of a recording's two byte streams with times.
# See docs/recording-format.md.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
ronny_app_library(recording ${RONNY_RECORDING_SOURCES})
target_link_libraries(ronny_recording PUBLIC ronny::protocol_cpp PRIVATE ronny::version)
set_target_properties(ronny_recording PROPERTIES POSITION_INDEPENDENT_CODE ON)
