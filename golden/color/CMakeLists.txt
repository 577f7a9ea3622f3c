# SPDX-License-Identifier: Apache-2.0
# Golden models of the color cores (docs/rgb565_to_gray.md, docs/color.md): RGB565 to gray and
# to HSV, the threshold and the streak finder.
add_library(helios_golden_color STATIC
    src/rgb565.cpp
    src/hsv.cpp
    src/hsv_threshold.cpp
    src/streak.cpp)
target_include_directories(helios_golden_color PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_golden_color PUBLIC helios_formats opencv_core)

# The color tests' inputs (photographs, generated targets, label masks), shared by these tests
# and the RTL tests of tb/color; header-only, no Verilator.
add_library(helios_color_scenes INTERFACE)
target_include_directories(helios_color_scenes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(helios_color_scenes INTERFACE helios_golden_color opencv_imgproc
    helios_vectors)

add_executable(test_golden_color
    tests/test_rgb565.cpp
    tests/test_hsv.cpp
    tests/test_hsv_threshold.cpp
    tests/test_streak.cpp)
target_link_libraries(test_golden_color PRIVATE helios_golden_color helios_color_scenes helios_data
    GTest::gtest_main)
gtest_discover_tests(test_golden_color PROPERTIES LABELS color-golden)
