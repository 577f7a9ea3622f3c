# SPDX-License-Identifier: Apache-2.0
# Target tracking (thesis chapter 5): radial distortion correction, SORT, the per-dot Kalman
# filters and the two-dot target's pose.
add_library(helios_sw_tracking STATIC
    src/brown_conrady.cpp
    src/dot_kalman.cpp
    src/dot_tracker.cpp
    src/radial_quadratic.cpp
    src/sort_gate.cpp
    src/target_tracker.cpp)
target_include_directories(helios_sw_tracking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_tracking PUBLIC helios_sw_estimation helios_sw_color Eigen3::Eigen
    opencv_core)

add_executable(test_sw_tracking
    tests/test_distortion.cpp
    tests/test_sort_kalman.cpp
    tests/test_target_hover.cpp)
target_link_libraries(test_sw_tracking PRIVATE helios_sw_tracking helios_sw_link helios_sw_testing
    helios_data opencv_calib3d opencv_video GTest::gtest_main)
gtest_discover_tests(test_sw_tracking PROPERTIES LABELS sw DISCOVERY_TIMEOUT 30)
