# kerf_add_module(<name> SOURCES ... DEPENDS ...): one static library per module of the
# architecture (doc/architecture.md); DEPENDS lists the modules and libraries it may use.
function(kerf_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(kerf_${name} STATIC ${ARG_SOURCES})
  target_include_directories(kerf_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(kerf_${name} PUBLIC ${ARG_DEPENDS})
  kerf_set_flags(kerf_${name})
endfunction()

function(kerf_set_flags target)
  target_compile_options(${target} PRIVATE ${KERF_WARN_FLAGS})
  target_compile_options(${target} PUBLIC ${KERF_FP_FLAGS} ${KERF_ARCH_FLAGS})
endfunction()
