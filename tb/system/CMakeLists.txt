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

# The soak run (docs/robustness.md, "Soak"): random scenarios of frames, stalls, faults, resets
# and register writes, label soak, outside `make test`. HELIOS_SOAK_SHARDS processes (one per
# CPU by default), shard i running seeds base + i, base + i + shards, ... for HELIOS_SOAK_SECONDS
# each; HELIOS_SOAK_SECONDS and HELIOS_SOAK_SEED_BASE in the environment override both at run
# time, so a CI job passes its own seed base and budget to the same command.
add_executable(test_system_soak tests/test_system_soak.cpp)
target_link_libraries(test_system_soak PRIVATE helios_tb_system helios_golden_system helios_data
    opencv_imgproc GTest::gtest CLI11::CLI11)
include(ProcessorCount)
ProcessorCount(helios_cpus)
if(helios_cpus EQUAL 0)
    set(helios_cpus 1)
endif()
set(HELIOS_SOAK_SHARDS ${helios_cpus} CACHE STRING "soak shards (ctest -L soak), one per CPU")
set(HELIOS_SOAK_SECONDS 60 CACHE STRING "seconds each soak shard runs new seeds for")
math(EXPR helios_last_shard "${HELIOS_SOAK_SHARDS} - 1")
foreach(shard RANGE ${helios_last_shard})
    add_test(NAME soak.shard${shard}
        COMMAND test_system_soak --shard ${shard} --shards ${HELIOS_SOAK_SHARDS}
                --seconds ${HELIOS_SOAK_SECONDS})
    # The run bounds itself (its budget, a watchdog on every wait); no ctest timeout cuts a
    # longer soak asked for through the environment.
    set_tests_properties(soak.shard${shard} PROPERTIES LABELS soak TIMEOUT 0)
endforeach()
