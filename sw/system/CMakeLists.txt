# SPDX-License-Identifier: Apache-2.0
# The on-board main loop and the device interface it drives: one software, two back ends (the
# verilated system top in tb/system, the golden models in golden/system).
add_library(helios_sw_system STATIC src/firmware.cpp src/compare.cpp src/settings.cpp)
target_include_directories(helios_sw_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_system PUBLIC helios_formats helios_sw_color helios_sw_estimation
    helios_sw_tracking helios_sw_link helios_sw_pq)

# The loop against a scripted device: what it configures, the mode rule, the packets, the
# comparison of two records.
add_executable(test_sw_system tests/test_firmware.cpp)
target_link_libraries(test_sw_system PRIVATE helios_sw_system helios_sw_testing GTest::gtest_main)
gtest_discover_tests(test_sw_system PROPERTIES LABELS sw)
