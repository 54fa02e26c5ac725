# Warnings are errors everywhere: ronny_warnings(target) for our own targets.
function(ronny_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror
    $<$<COMPILE_LANGUAGE:C>:-pedantic>)
endfunction()
