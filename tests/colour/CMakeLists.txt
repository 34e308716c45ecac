# Colour vision (engine/eye/colour_*), the shared colour-pass header and builtin:color-plates.
add_executable(eyesim_colour_tests
    machado_test.cpp
    dichromat_test.cpp
    reference_vectors_test.cpp
    cvd_options_test.cpp
    colour_block_test.cpp)
target_link_libraries(eyesim_colour_tests PRIVATE eyesim_eye GTest::gtest_main eyesim_warnings)
gtest_discover_tests(eyesim_colour_tests)

# glsl/shared/colour.h must also compile as GLSL 4.50.
find_program(GLSLANG_VALIDATOR glslangValidator)
if(GLSLANG_VALIDATOR)
  add_test(NAME colour.glsl_compiles
           COMMAND ${GLSLANG_VALIDATOR} -l -I${PROJECT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_SOURCE_DIR}/colour_pass_check.frag)
endif()

# builtin:color-plates, checked with the colour-vision transforms above.
if(TARGET eyesim_scene)
  add_executable(eyesim_color_plates_tests color_plates_test.cpp)
  target_link_libraries(eyesim_color_plates_tests PRIVATE eyesim_scene eyesim_eye GTest::gtest_main eyesim_warnings)
  gtest_discover_tests(eyesim_color_plates_tests)
endif()

# The shared colour functions on the GPU (llvmpipe).
if(TARGET eyesim_gl)
  add_executable(eyesim_colour_gl_tests colour_gl_test.cpp)
  target_link_libraries(eyesim_colour_gl_tests PRIVATE eyesim_gl eyesim_eye GTest::gtest_main eyesim_warnings)
  gtest_discover_tests(eyesim_colour_gl_tests PROPERTIES LABELS gl ENVIRONMENT LP_NUM_THREADS=2 DISCOVERY_TIMEOUT 60)
endif()
