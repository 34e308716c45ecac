# eyesim_embed_files(TARGET <lib> NAMESPACE <ns> ROOT <dir> FILES <f>...)
# Builds a static library whose one function, <ns>::embeddedFile(path), returns the bytes of each
# file (path relative to ROOT, e.g. "shared/scene_layout.h"), so shaders never depend on the
# working directory. The table is regenerated whenever a file changes.
function(eyesim_embed_files)
  cmake_parse_arguments(E "" "TARGET;NAMESPACE;ROOT" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${E_TARGET}_embedded.cpp)
  set(abs_files)
  foreach(f ${E_FILES})
    list(APPEND abs_files ${E_ROOT}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/embed_files.py
            --namespace ${E_NAMESPACE} --root ${E_ROOT} --out ${out} ${E_FILES}
    DEPENDS ${abs_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.py
    COMMENT "Embedding ${E_TARGET} files"
    VERBATIM)
  add_library(${E_TARGET} STATIC ${out})
  set_target_properties(${E_TARGET} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
