# macOS (untested here): ronny-station becomes an app bundle; macdeployqt
# copies the Qt frameworks into it at install time.
set_target_properties(ronny-station PROPERTIES
  MACOSX_BUNDLE ON
  MACOSX_BUNDLE_BUNDLE_NAME "Ronny Ground Station"
  MACOSX_BUNDLE_GUI_IDENTIFIER ${RONNY_APP_ID}
  MACOSX_BUNDLE_BUNDLE_VERSION ${PROJECT_VERSION}
  MACOSX_BUNDLE_SHORT_VERSION_STRING ${PROJECT_VERSION})
find_program(RONNY_MACDEPLOYQT macdeployqt HINTS "${Qt6_DIR}/../../../bin")
if(RONNY_MACDEPLOYQT)
  install(CODE "execute_process(COMMAND \"${RONNY_MACDEPLOYQT}\"
                 \"\${CMAKE_INSTALL_PREFIX}/ronny-station.app\")")
else()
  message(WARNING "macdeployqt not found: the bundle would lack the Qt frameworks")
endif()
