# SPDX-License-Identifier: Apache-2.0
# The autopilot link (thesis 2.5.3): setpoints from an estimate, and their serial packets.
add_library(helios_sw_link STATIC src/packet.cpp src/setpoints.cpp)
target_include_directories(helios_sw_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_link PUBLIC helios_sw_estimation)

add_executable(test_sw_link tests/test_packet.cpp)
target_link_libraries(test_sw_link PRIVATE helios_sw_link helios_sw_testing GTest::gtest_main)
gtest_discover_tests(test_sw_link PROPERTIES LABELS sw)
