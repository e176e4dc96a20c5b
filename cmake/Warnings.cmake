# Project-wide warnings for our own targets (not applied to third-party headers).
function(mvreid_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter -Wno-restrict)
endfunction()
