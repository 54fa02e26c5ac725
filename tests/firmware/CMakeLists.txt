# Host tests of the firmware cores: one folder per core (bus, control,
# sensor, comm, ...), each added once it has a CMakeLists.txt.
file(GLOB ronny_firmware_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS ronny_firmware_test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
