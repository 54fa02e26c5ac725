# The .deb as a user gets it: built with CPack, its file list checked, unpacked
# into a temporary root, both programs run from there, and the desktop and
# AppStream files validated.
if(NOT UNIX OR APPLE OR NOT TARGET ronny-station)
  return()
endif()
add_test(NAME packaging.deb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb-check ${PROJECT_VERSION})
set_tests_properties(packaging.deb PROPERTIES TIMEOUT 600 RUN_SERIAL ON LABELS packaging)
