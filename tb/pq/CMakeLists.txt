# SPDX-License-Identifier: Apache-2.0
# pq_core: RTL against the golden stream model on synthetic streams and fed by the Harris RTL.
add_library(helios_tb_pq INTERFACE)
target_include_directories(helios_tb_pq INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helios_tb_pq INTERFACE helios_tb helios_golden_pq)

add_executable(test_pq_rtl test_pq_rtl.cpp)
target_link_libraries(test_pq_rtl PRIVATE helios_tb_pq helios_tb_gtest helios_model_Vpq_core
    helios_model_Vpq_core_n4)
gtest_discover_tests(test_pq_rtl NO_PRETTY_VALUES PROPERTIES LABELS pq DISCOVERY_TIMEOUT 60)

# Fed by the Harris RTL: both verilated cores in lockstep (full-size frames: the slow part).
add_executable(test_pq_harris test_pq_harris.cpp)
target_link_libraries(test_pq_harris PRIVATE helios_tb_pq helios_tb_harris helios_tb_gtest
    helios_model_Vpq_core helios_model_Vharris_core)
gtest_discover_tests(test_pq_harris NO_PRETTY_VALUES PROPERTIES LABELS pq DISCOVERY_TIMEOUT 60)
