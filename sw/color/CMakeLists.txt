# SPDX-License-Identifier: Apache-2.0
# Software half of the color path (docs/color.md section 5): streak records to connected
# components.
add_library(helios_sw_color STATIC src/components.cpp src/streak_words.cpp)
target_include_directories(helios_sw_color PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_color PUBLIC helios_formats)

# Checked against cv::connectedComponentsWithStats; the golden streak finder makes the streaks.
add_executable(test_sw_color tests/test_components.cpp)
target_link_libraries(test_sw_color PRIVATE helios_sw_color helios_golden_color helios_data
    opencv_imgproc helios_vectors GTest::gtest_main)
gtest_discover_tests(test_sw_color PROPERTIES LABELS color-sw)
