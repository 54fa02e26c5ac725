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

function(ronny_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra ${RONNY_WERROR_FLAG}
    $<$<COMPILE_LANGUAGE:C>:-pedantic>)
endfunction()
