# Generates the OpenGL 4.5 core loader with glad2 (Debian python3-glad) at build time.
# --reproducible makes glad use its bundled Khronos XML instead of downloading it (we build offline).
set(EYESIM_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(EYESIM_GLAD_SOURCES ${EYESIM_GLAD_DIR}/src/gl.c)
find_program(GLAD_EXECUTABLE glad REQUIRED)
add_custom_command(
  OUTPUT ${EYESIM_GLAD_SOURCES} ${EYESIM_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5
          --extensions GL_KHR_debug,GL_ARB_gl_spirv --out-path ${EYESIM_GLAD_DIR} c
  COMMENT "Generating the GL 4.5 core loader with glad2"
  VERBATIM)
add_library(eyesim_glad STATIC ${EYESIM_GLAD_SOURCES})
target_include_directories(eyesim_glad SYSTEM PUBLIC ${EYESIM_GLAD_DIR}/include)
set_target_properties(eyesim_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(eyesim_glad PUBLIC ${CMAKE_DL_LIBS})
