# Where the programs and their bundled data live. Installed: bin/ and
# share/ronny under the prefix. The build tree has the same layout (the
# programs in <build>/bin, the data staged in <build>/share/ronny by
# packaging/CMakeLists.txt), so a program finds its data by one path
# relative to itself, installed or not, and no path of the build machine is
# compiled into it.
include(GNUInstallDirs)
set(RONNY_DATA_DIR ${CMAKE_INSTALL_DATADIR}/ronny)
set(RONNY_BUILD_BIN_DIR ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(RONNY_BUILD_DATA_DIR ${PROJECT_BINARY_DIR}/${RONNY_DATA_DIR})
# "../share/ronny": the data folder seen from the programs' folder.
file(RELATIVE_PATH RONNY_DATA_FROM_PROGRAM ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${RONNY_DATA_DIR})

# ronny_program(target): a program that is installed, built into <build>/bin.
function(ronny_program target)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RONNY_BUILD_BIN_DIR})
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} BUNDLE DESTINATION .)
endfunction()
