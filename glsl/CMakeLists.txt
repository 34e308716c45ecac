# Every file under glsl/ is embedded; the renderer's #include resolver reads them from here.
file(GLOB_RECURSE EYESIM_GLSL_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.comp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/shared/*.h)
eyesim_embed_files(TARGET eyesim_glsl NAMESPACE eyesim::glsl ROOT ${CMAKE_CURRENT_SOURCE_DIR}
                   FILES ${EYESIM_GLSL_FILES})
target_include_directories(eyesim_glsl PUBLIC ${PROJECT_SOURCE_DIR})
