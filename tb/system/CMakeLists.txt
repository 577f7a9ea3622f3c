# SPDX-License-Identifier: Apache-2.0
# The system top: its register bus, interrupts and SRAM write-back tested from the register
# map's own table, and the RTL back end of the on-board software (helios_tb_system).
add_library(helios_tb_system STATIC src/rtl_device.cpp)
target_include_directories(helios_tb_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_tb_system PUBLIC helios_tb helios_sw_system helios_tb_camera PRIVATE helios_tb_tm
    helios_model_Vhelios_top)

add_executable(test_system_rtl tests/test_registers.cpp tests/test_system.cpp
    tests/test_system_raw.cpp)
target_link_libraries(test_system_rtl PRIVATE helios_tb_system helios_tb_tm helios_golden_system
    helios_golden_color helios_data opencv_imgproc helios_tb_gtest
    helios_model_Vhelios_top)
gtest_discover_tests(test_system_rtl NO_PRETTY_VALUES PROPERTIES LABELS system DISCOVERY_TIMEOUT 60)

# Faults (docs/robustness.md): broken camera streams, soft resets in mid-work, full FIFOs.
add_executable(test_system_fault tests/test_system_fault.cpp)
target_link_libraries(test_system_fault PRIVATE helios_tb_system helios_golden_system
    helios_golden_tm helios_data opencv_imgproc opencv_imgcodecs helios_tb_gtest)
gtest_discover_tests(test_system_fault NO_PRETTY_VALUES PROPERTIES LABELS system-fault
    DISCOVERY_TIMEOUT 60)
