# SPDX-License-Identifier: Apache-2.0
# Golden model of pq_core (docs/pq.md sections 1-4): the hardware queue semantics, the ideal
# full-sort reference, the stream framing, and the comparison of the two lists.
add_library(helios_golden_pq STATIC
    src/pq.cpp
    src/pq_divergence.cpp
    src/pq_stream.cpp)
target_include_directories(helios_golden_pq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_golden_pq PUBLIC helios_formats)

add_executable(test_golden_pq tests/test_pq_golden.cpp tests/test_pq_stream.cpp
    tests/test_pq_divergence.cpp)
target_link_libraries(test_golden_pq PRIVATE helios_golden_pq helios_golden_harris helios_data
    helios_vectors GTest::gtest_main)
gtest_discover_tests(test_golden_pq PROPERTIES LABELS pq-golden DISCOVERY_TIMEOUT 30)
