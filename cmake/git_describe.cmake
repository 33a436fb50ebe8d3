# `git describe` of the source tree, in two uses:
#  - included, kerf_git_describe(VAR DIR) sets VAR (configure time, for the libraries);
#  - as a script, cmake -DSOURCE_DIR=... -DOUTPUT=... -P git_describe.cmake writes it as a
#    header for the kerf executable at every build, touched only when the text changes, so
#    an unchanged tree rebuilds nothing.
function(kerf_git_describe var dir)
  execute_process(COMMAND git describe --always --dirty --tags
    WORKING_DIRECTORY ${dir} OUTPUT_VARIABLE describe
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT describe)
    set(describe "unknown")
  endif()
  set(${var} "${describe}" PARENT_SCOPE)
endfunction()

if(CMAKE_SCRIPT_MODE_FILE)
  kerf_git_describe(describe ${SOURCE_DIR})
  file(WRITE ${OUTPUT}.new "#pragma once\n#define KERF_BUILD_GIT_DESCRIBE \"${describe}\"\n")
  file(COPY_FILE ${OUTPUT}.new ${OUTPUT} ONLY_IF_DIFFERENT)
  file(REMOVE ${OUTPUT}.new)
endif()
