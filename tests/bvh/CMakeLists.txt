# The BVH layer (engine/bvh): builders, flat GPU layout, validation, CPU traversal, Embree reference.
add_executable(eyesim_bvh_tests
    traversal_test.cpp
    watertight_test.cpp
    embree_agreement_test.cpp
    validation_test.cpp
    build_test.cpp
    sah_test.cpp)
target_link_libraries(eyesim_bvh_tests PRIVATE eyesim_bvh GTest::gtest_main GTest::gmock eyesim_warnings)
gtest_discover_tests(eyesim_bvh_tests)
