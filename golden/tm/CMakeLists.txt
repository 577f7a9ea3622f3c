# SPDX-License-Identifier: Apache-2.0
# Golden model of the template-matching correlator (docs/tm.md) and its checks against OpenCV.
add_library(helios_golden_tm STATIC src/tm.cpp)
target_include_directories(helios_golden_tm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_golden_tm PUBLIC helios_formats opencv_core)

add_executable(test_golden_tm tests/test_tm.cpp)
target_link_libraries(test_golden_tm PRIVATE helios_golden_tm helios_golden_harris helios_data
    opencv_imgproc helios_vectors GTest::gtest_main)
gtest_discover_tests(test_golden_tm PROPERTIES LABELS tm-golden)
