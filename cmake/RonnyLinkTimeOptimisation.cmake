# Link-time optimisation of the simulator in Release builds with gcc. At
# every 250 us step the world, the simulated bus and UART and the three
# firmware cores call many small functions of each other's files; inlined
# across files at link time, a mission runs about a third faster
# (tests/bench/sim_bench.cpp). gcc only: its linker plugin also links
# these objects into programs that are not optimised so themselves (the
# tests, the station); clang's objects would need a linker of its own. The
# results are unchanged: the pinned mission streams hold either way.
# RONNY_LTO turns it off: the test command's release build (the
# release-check preset) does, since it only changes the link and costs CI minutes.
include(CheckIPOSupported)
option(RONNY_LTO "Link the simulator with link-time optimisation (gcc Release builds)" ON)

function(ronny_link_time_optimised)
  if(NOT RONNY_LTO OR NOT CMAKE_BUILD_TYPE STREQUAL "Release" OR NOT CMAKE_C_COMPILER_ID STREQUAL "GNU"
     OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    return()
  endif()
  check_ipo_supported(RESULT supported OUTPUT reason LANGUAGES C CXX)
  if(NOT supported)
    message(STATUS "Link-time optimisation not supported: ${reason}")
    return()
  endif()
  set_property(TARGET ${ARGN} PROPERTY INTERPROCEDURAL_OPTIMIZATION TRUE)
endfunction()
