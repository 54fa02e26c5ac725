# CPack: .deb and .tar.gz on Linux; NSIS (with windeployqt) on Windows; a
# drag-and-drop app bundle (with macdeployqt) on macOS. Only the Linux paths
# are built and tested here (packaging/README.md).
set(CPACK_PACKAGE_NAME ${RONNY_PACKAGE_NAME})
set(CPACK_PACKAGE_VENDOR "Ronny developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Ground station, simulator and tools of the Ronny rescue robot")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGE_INSTALL_DIRECTORY "Ronny")
set(CPACK_STRIP_FILES ON)

if(WIN32)
  set(CPACK_GENERATOR NSIS ZIP)
  include(${CMAKE_CURRENT_LIST_DIR}/windows/deploy.cmake)
elseif(APPLE)
  set(CPACK_GENERATOR DragNDrop)
  include(${CMAKE_CURRENT_LIST_DIR}/macos/deploy.cmake)
else()
  set(CPACK_GENERATOR DEB TGZ)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION electronics)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  # The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; CPack indents these lines.
  set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
      "The Qt 6 ground station shows the map the robot builds, its sensors and\nodometry, drives it by keyboard in manual mode and tunes its regulator,\nover the robot's Bluetooth serial port or a built-in simulated robot.\nThe ronny tool decodes and encodes the protocol, runs the simulated robot\nand whole missions, and reads session recordings.")
endif()
include(CPack)
