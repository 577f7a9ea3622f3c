# SPDX-License-Identifier: Apache-2.0
# The one reader of HELIOS_SEED and the rerun command, on its own so that tests which simulate no
# RTL (sw/testing) use it without the Verilator runtime.
add_library(helios_tb_seed STATIC
    src/env.cpp
    src/seed.cpp)
target_include_directories(helios_tb_seed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The shipped test vectors through libpng (no OpenCV imgcodecs), for every test that reads them.
find_package(PNG REQUIRED)
add_library(helios_vectors STATIC src/vectors.cpp)
target_include_directories(helios_vectors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_vectors PUBLIC helios_data opencv_core PRIVATE opencv_imgproc PNG::PNG)

# The co-simulation harness every core's tests use: Sim, AXI4-Stream agents and monitors, the
# Bench base, the scoreboard, traces, cycle accounting and the shared test images. It links only
# the Verilator runtime: each test links the models it drives.
add_library(helios_tb STATIC
    src/context.cpp
    src/coverage.cpp
    src/cycles.cpp
    src/format.cpp
    src/random.cpp
    src/rerun.cpp
    src/scoreboard.cpp
    src/stall.cpp
    src/trace.cpp)
target_include_directories(helios_tb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_tb PUBLIC helios_tb_seed helios_vectors helios_verilator_rt
    helios_formats helios_data opencv_core opencv_imgproc)

# What a core's gtest executable links: the harness (incl. gtest_support.hpp) plus gtest_main.
add_library(helios_tb_gtest INTERFACE)
target_link_libraries(helios_tb_gtest INTERFACE helios_tb GTest::gtest GTest::gtest_main)

add_executable(test_harness tests/test_harness.cpp)
target_link_libraries(test_harness PRIVATE helios_tb_gtest helios_model_Vaxis_fifo
    helios_model_Voverflow_counter_w23)
# NO_PRETTY_VALUES keeps ctest names equal to gtest names ("Modes/Suite.Test/Both"), which is
# what the rerun hint printed on failure matches.
gtest_discover_tests(test_harness NO_PRETTY_VALUES PROPERTIES LABELS harness)

# The vectors' reader against cv::imread: the one test executable here that links imgcodecs.
add_executable(test_vectors tests/test_vectors.cpp)
target_link_libraries(test_vectors PRIVATE helios_vectors opencv_imgcodecs opencv_imgproc
    GTest::gtest_main)
gtest_discover_tests(test_vectors PROPERTIES LABELS harness)
