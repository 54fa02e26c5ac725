# ccache in front of every compiler of a build when it is installed: a file
# compiled before with the same flags (in another build folder of the same
# sources, or the same commit built again) comes from the cache. Optional:
# without ccache, or with RONNY_CCACHE=OFF, the compilers run directly. A
# launcher given on the command line (-DCMAKE_CXX_COMPILER_LAUNCHER=...) is
# kept. The builds this one starts (the AVR images, the fuzz targets) are
# given the same launchers.
option(RONNY_CCACHE "Compile through ccache when it is installed" ON)
if(RONNY_CCACHE)
  find_program(RONNY_CCACHE_PROGRAM ccache)
  foreach(lang C CXX)
    if(RONNY_CCACHE_PROGRAM AND NOT CMAKE_${lang}_COMPILER_LAUNCHER)
      set(CMAKE_${lang}_COMPILER_LAUNCHER ${RONNY_CCACHE_PROGRAM})
    endif()
  endforeach()
endif()
