# Project-wide warnings for our own targets (not applied to third-party headers).
function(mvreid_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's -Wrestrict misfires inside libstdc++'s string code.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()
