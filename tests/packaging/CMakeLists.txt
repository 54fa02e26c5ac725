# The .deb as a user gets it (tests/packaging/check_deb.sh), made from this
# build when it is a release build: in the test command, the release-check
# build (its ctest preset "package"); a sanitizer build cannot be packed.
if(NOT UNIX OR APPLE OR NOT RONNY_BUILD_STATION)
  return()
endif()
if(NOT RONNY_SANITIZE)
  add_test(NAME packaging.deb
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/deb-check ${PROJECT_VERSION} ${PROJECT_SOURCE_DIR})
  set_tests_properties(packaging.deb PROPERTIES TIMEOUT 600 LABELS packaging)
endif()

# A run from the build tree finds the bundled maze the same way as an
# installed one: the build stages the data beside bin/.
add_test(NAME packaging.build_tree_finds_bundled_maze
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/station_opens_bundled_maze.sh $<TARGET_FILE:ronny-station>
                 ${CMAKE_CURRENT_BINARY_DIR}/build-tree-run)
set_tests_properties(packaging.build_tree_finds_bundled_maze PROPERTIES TIMEOUT 120 LABELS packaging)
