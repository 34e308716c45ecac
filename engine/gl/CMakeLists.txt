file(GLOB EYESIM_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(eyesim_gl STATIC ${EYESIM_GL_SOURCES})
target_link_libraries(eyesim_gl PUBLIC eyesim_core eyesim_glad eyesim_glsl PRIVATE eyesim_warnings)
