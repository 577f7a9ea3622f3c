# SPDX-License-Identifier: Apache-2.0
# Color cores against their golden models: RGB565 to gray (the Harris input), and the HSV path
# (converter, threshold, streak finder and the whole path; the path's records also go through
# the software components).
add_library(helios_tb_color INTERFACE)
target_include_directories(helios_tb_color INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helios_tb_color INTERFACE helios_tb helios_golden_color helios_color_scenes)

add_executable(test_color_rtl test_rgb565_to_gray.cpp)
target_link_libraries(test_color_rtl PRIVATE helios_tb_color helios_tb_gtest
    helios_model_Vrgb565_to_gray)
gtest_discover_tests(test_color_rtl PROPERTIES LABELS color-harris)

add_executable(test_color_hsv_rtl
    test_rgb565_to_hsv.cpp
    test_hsv_threshold.cpp
    test_streak_finder.cpp
    test_color_path.cpp)
target_link_libraries(test_color_hsv_rtl PRIVATE helios_tb_color helios_sw_color helios_tb_gtest
    helios_model_Vrgb565_to_hsv helios_model_Vhsv_threshold8 helios_model_Vstreak_finder8
    helios_model_Vcolor_path)
gtest_discover_tests(test_color_hsv_rtl NO_PRETTY_VALUES PROPERTIES LABELS color DISCOVERY_TIMEOUT 60)
