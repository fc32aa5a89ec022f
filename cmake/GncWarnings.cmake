# gnc_warnings(<target>): the project's warning set; generated DDS code is kept out of it.
function(gnc_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(GNC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
