# Tests of the project's build rules (cmake/, docs/architecture.md "The
# rules"). The allowed links are checked when the project is configured
# (cmake/RonnyArchitecture.cmake); the include style is checked here, over
# every source of app/, firmware/ and tests/.
ronny_add_test(include_style
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/include_style.cmake)
