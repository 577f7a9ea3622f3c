# SPDX-License-Identifier: Apache-2.0
# The one reader of HELIOS_SEED and the rerun command, on its own so that tests which simulate no
# RTL (sw/testing) use it without the Verilator runtime.
add_library(helios_tb_seed STATIC
    src/env.cpp
    src/seed.cpp)
target_include_directories(helios_tb_seed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The co-simulation harness every core's tests use: Sim, AXI4-Stream agents and monitors, the
# Bench base, the scoreboard, traces, cycle accounting and the shared test images. It links only
# the Verilator runtime: each test links the models it drives.
add_library(helios_tb STATIC
    src/cycles.cpp
    src/format.cpp
    src/random.cpp
    src/rerun.cpp
    src/scoreboard.cpp
    src/stall.cpp
    src/trace.cpp)
target_include_directories(helios_tb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_tb PUBLIC helios_tb_seed helios_verilator_rt helios_formats helios_data opencv_core
    opencv_imgproc opencv_imgcodecs)

# What a core's gtest executable links: the harness (incl. gtest_support.hpp) plus gtest_main.
add_library(helios_tb_gtest INTERFACE)
target_link_libraries(helios_tb_gtest INTERFACE helios_tb GTest::gtest GTest::gtest_main)

add_executable(test_harness tests/test_harness.cpp)
target_link_libraries(test_harness PRIVATE helios_tb_gtest helios_model_Vaxis_fifo)
# NO_PRETTY_VALUES keeps ctest names equal to gtest names ("Modes/Suite.Test/Both"), which is
# what the rerun hint printed on failure matches.
gtest_discover_tests(test_harness NO_PRETTY_VALUES PROPERTIES LABELS harness)
