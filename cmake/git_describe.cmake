# cmake -DSOURCE_DIR=... -DOUTPUT=... -P git_describe.cmake: writes the tree's `git describe`
# as a header for the kerf executable, at every build; the file is touched only when the
# text changes, so an unchanged tree rebuilds nothing.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE describe
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT describe)
  set(describe "unknown")
endif()
file(WRITE ${OUTPUT}.new "#pragma once\n#define KERF_BUILD_GIT_DESCRIBE \"${describe}\"\n")
file(COPY_FILE ${OUTPUT}.new ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.new)
