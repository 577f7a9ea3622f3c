# SPDX-License-Identifier: Apache-2.0
# Harris core: the RTL-vs-golden regression, and the bench the helios command reuses.
add_library(helios_tb_harris INTERFACE)
target_include_directories(helios_tb_harris INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helios_tb_harris INTERFACE helios_tb helios_golden_harris)

add_executable(test_harris_rtl test_harris_rtl.cpp)
target_link_libraries(test_harris_rtl PRIVATE helios_tb_harris helios_tb_gtest
    helios_model_Vharris_core helios_model_Vharris_core_17x9)
gtest_discover_tests(test_harris_rtl PROPERTIES LABELS harris DISCOVERY_TIMEOUT 60)
