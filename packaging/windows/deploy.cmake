# Windows (untested here): windeployqt copies the Qt DLLs and plugins next to
# the installed ronny-station.exe, then NSIS packs the install tree.
set_target_properties(ronny-station PROPERTIES WIN32_EXECUTABLE ON)
find_program(RONNY_WINDEPLOYQT windeployqt HINTS "${Qt6_DIR}/../../../bin")
if(RONNY_WINDEPLOYQT)
  install(CODE "execute_process(COMMAND \"${RONNY_WINDEPLOYQT}\" --release --no-translations
                 \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/ronny-station.exe\")")
else()
  message(WARNING "windeployqt not found: the installer would lack the Qt DLLs")
endif()
set(CPACK_NSIS_DISPLAY_NAME "Ronny Ground Station")
set(CPACK_NSIS_CREATE_ICONS_EXTRA
    "CreateShortCut '$SMPROGRAMS\\\\$STARTMENU_FOLDER\\\\Ronny Ground Station.lnk' '$INSTDIR\\\\bin\\\\ronny-station.exe'")
set(CPACK_NSIS_DELETE_ICONS_EXTRA "Delete '$SMPROGRAMS\\\\$START_MENU\\\\Ronny Ground Station.lnk'")
