find_package(GTest REQUIRED)
include(GoogleTest)

# The test folders mirror the source tree.
foreach(dir protocol cli firmware sim emu station fuzz bench packaging recording)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
