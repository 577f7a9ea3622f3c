# SPDX-License-Identifier: Apache-2.0
# Motion estimation (thesis chapter 4): two-point similarity, RANSAC, sub-pixel and least-squares
# refinement, the hover accumulator.
add_library(helios_sw_estimation STATIC
    src/gradient_refine.cpp
    src/hover.cpp
    src/ransac.cpp
    src/search_prediction.cpp
    src/similarity_lsq.cpp
    src/subpixel.cpp
    src/two_point_similarity.cpp)
target_include_directories(helios_sw_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_estimation PUBLIC helios_formats PRIVATE Eigen3::Eigen)

add_executable(test_sw_estimation
    tests/test_types.cpp
    tests/test_two_point.cpp
    tests/test_subpixel.cpp
    tests/test_gradient_refine.cpp
    tests/test_ransac.cpp
    tests/test_ransac_vs_opencv.cpp)
target_link_libraries(test_sw_estimation PRIVATE helios_sw_estimation helios_sw_testing
    helios_experiments GTest::gtest_main)
gtest_discover_tests(test_sw_estimation PROPERTIES LABELS sw DISCOVERY_TIMEOUT 30)
