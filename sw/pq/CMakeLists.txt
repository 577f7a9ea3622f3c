# SPDX-License-Identifier: Apache-2.0
# Software side of the priority queue (docs/pq.md section 8): reading pq_core's lists and the
# thesis's minimum-distance correlation of two consecutive frames.
add_library(helios_sw_pq STATIC src/correlate.cpp src/list.cpp src/match_check.cpp)
target_include_directories(helios_sw_pq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_pq PUBLIC helios_sw_estimation helios_formats)

add_executable(test_sw_pq tests/test_correlate.cpp)
target_link_libraries(test_sw_pq PRIVATE helios_sw_pq GTest::gtest_main)
gtest_discover_tests(test_sw_pq PROPERTIES LABELS pq-sw)
