# SPDX-License-Identifier: Apache-2.0
# Template matcher: RTL against the golden model, with the SRAM model's protocol checks and exact
# cycle counts.
add_library(helios_tb_tm INTERFACE)
target_include_directories(helios_tb_tm INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helios_tb_tm INTERFACE helios_tb helios_golden_tm)

add_executable(test_tm_rtl test_tm_rtl.cpp)
target_link_libraries(test_tm_rtl PRIVATE helios_tb_tm helios_tb_harris helios_tb_gtest
    helios_model_Vharris_core helios_model_Vtm_core helios_model_Vtm_core_p1
    helios_model_Vtm_core_p2)
gtest_discover_tests(test_tm_rtl NO_PRETTY_VALUES PROPERTIES LABELS tm DISCOVERY_TIMEOUT 60)

add_executable(test_tm_geometry test_tm_geometry.cpp)
target_link_libraries(test_tm_geometry PRIVATE helios_tb_tm helios_tb_gtest helios_model_Vtm_geometry)
gtest_discover_tests(test_tm_geometry PROPERTIES LABELS tm DISCOVERY_TIMEOUT 60)

add_executable(test_tm_predict test_tm_predict.cpp)
target_link_libraries(test_tm_predict PRIVATE helios_tb_tm helios_tb_gtest helios_model_Vtm_predict)
gtest_discover_tests(test_tm_predict PROPERTIES LABELS tm DISCOVERY_TIMEOUT 60)

# Faults (docs/robustness.md): broken pixel streams, an owed marker, resets in mid-work.
add_executable(test_tm_fault test_tm_fault.cpp)
target_link_libraries(test_tm_fault PRIVATE helios_tb_tm helios_tb_gtest helios_model_Vtm_core_p1)
gtest_discover_tests(test_tm_fault NO_PRETTY_VALUES PROPERTIES LABELS tm-fault DISCOVERY_TIMEOUT 60)
