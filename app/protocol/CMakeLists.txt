# The shared protocol library: plain C99 for the firmware and the app, plus a
# thin C++ layer (typed messages, JSON) for the ground station and the tools.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
# The C sources for the folders that compile them again (the AVR images,
# tests/protocol's 16-bit variant).
set(RONNY_PROTOCOL_C_SOURCES ${RONNY_PROTOCOL_C_SOURCES}
    CACHE INTERNAL "C sources of the protocol library (also compiled for the AVR)")

# Everything, the firmware too, includes its headers from app/:
# "protocol/ronny_protocol.h".
add_library(ronny_protocol STATIC ${RONNY_PROTOCOL_C_SOURCES})
add_library(ronny::protocol ALIAS ronny_protocol)
target_include_directories(ronny_protocol PUBLIC ${PROJECT_SOURCE_DIR}/app)
set_target_properties(ronny_protocol PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
                                                POSITION_INDEPENDENT_CODE ON)
ronny_warnings(ronny_protocol)

find_package(nlohmann_json 3.10 REQUIRED)
add_library(ronny_protocol_cpp STATIC ${RONNY_PROTOCOL_CPP_SOURCES})
add_library(ronny::protocol_cpp ALIAS ronny_protocol_cpp)
target_link_libraries(ronny_protocol_cpp PUBLIC ronny_protocol nlohmann_json::nlohmann_json)
set_target_properties(ronny_protocol_cpp PROPERTIES POSITION_INDEPENDENT_CODE ON)
ronny_warnings(ronny_protocol_cpp)

# The protocol library must stay portable C99: compile it as such with the
# other host compiler as well (clang when building with gcc), and for the
# ATmega1284P, whenever those compilers are present.
include(${PROJECT_SOURCE_DIR}/cmake/RonnyPortabilityChecks.cmake)
ronny_portability_checks("${RONNY_PROTOCOL_C_SOURCES}")
# The decoder reads a frame's payload through a chain of tests in order of
# frequency (ronny_payload_read.h); as one jump table it mispredicts on a
# mixed stream and the decoder runs at less than half the speed.
set_source_files_properties(ronny_decoder.c PROPERTIES COMPILE_OPTIONS -fno-jump-tables)
