# One GoogleTest executable per *_test.cpp in this folder (the renderer's tests and the ray
# caster's); all of them need GL, so all carry the "gl" label and run llvmpipe on 2 threads.
file(GLOB EYESIM_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${EYESIM_RENDER_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(render_${name} ${src})
  target_link_libraries(render_${name} PRIVATE eyesim_render GTest::gtest_main eyesim_warnings)
  target_include_directories(render_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(render_${name} PROPERTIES LABELS gl ENVIRONMENT LP_NUM_THREADS=2 DISCOVERY_TIMEOUT 60)
endforeach()
