# SPDX-License-Identifier: Apache-2.0
# Golden model of harris_core (docs/harris.md), and its checks against OpenCV's Harris.
add_library(helios_golden_harris STATIC src/harris.cpp)
target_include_directories(helios_golden_harris PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_golden_harris PUBLIC helios_formats opencv_core)

# One label, matched as a regular expression by both `ctest -L golden` and `ctest -L harris`
# (gtest_discover_tests keeps only the first of a list of labels).
add_executable(test_golden_harris tests/test_harris.cpp tests/test_opencv_compare.cpp)
target_link_libraries(test_golden_harris PRIVATE helios_golden_harris helios_golden_color helios_data opencv_imgproc
    opencv_imgcodecs GTest::gtest_main)
gtest_discover_tests(test_golden_harris PROPERTIES LABELS harris-golden)
