# SPDX-License-Identifier: Apache-2.0
# The golden back end of the on-board software (sw/system's Device): the whole system top's
# frame from the golden models, and the benchmark of its speed (docs/performance.md).
add_library(helios_golden_system STATIC src/system_device.cpp)
target_include_directories(helios_golden_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_golden_system PUBLIC helios_sw_system helios_golden_harris
    helios_golden_tm helios_golden_pq helios_golden_color helios_golden_camera opencv_core)

# Each result of a frame against the golden model it comes from, and the main loop on it.
add_executable(test_golden_system tests/test_system_device.cpp)
target_link_libraries(test_golden_system PRIVATE helios_golden_system helios_data opencv_imgproc
    helios_vectors GTest::gtest_main)
gtest_discover_tests(test_golden_system PROPERTIES LABELS system-golden)

# Built, not run by ctest: wall-clock figures of docs/performance.md.
add_executable(bench_golden_system bench/bench_golden_system.cpp)
target_link_libraries(bench_golden_system PRIVATE helios_golden_system helios_data
    opencv_imgproc opencv_imgcodecs benchmark::benchmark)
