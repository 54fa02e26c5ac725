# Warnings everywhere: ronny_warnings(target) for our own targets. They are
# errors only with RONNY_WERROR (the debug/CI preset), where the project
# knows the compiler; a user's newer or older compiler may warn about things
# ours does not, and that must not stop their build.
#
# RONNY_WERROR_FLAG is "-Werror" or empty, for the compilers and projects
# that do not go through ronny_warnings (portability checks, the AVR images,
# the fuzzers): they pass it on.
if(RONNY_WERROR)
  set(RONNY_WERROR_FLAG -Werror)
else()
  set(RONNY_WERROR_FLAG "")
endif()

# In a unity build (CMAKE_UNITY_BUILD: the release test builds) each source
# is included into a batch file, so gcc takes it for a header and warns that a
# test's fixture in an anonymous namespace is the base of a class outside it
# (-Wsubobject-linkage), a warning meant for headers only.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(ronny_unity_flags $<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage>)
endif()

function(ronny_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra ${RONNY_WERROR_FLAG}
    $<$<COMPILE_LANGUAGE:C>:-pedantic> ${ronny_unity_flags})
endfunction()
