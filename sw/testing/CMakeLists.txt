# SPDX-License-Identifier: Apache-2.0
# Test-only helpers shared by the software's tests and benchmarks: seeds, synthetic pairs with
# known motion, a reference SSD matcher. Never linked into on-board code.
add_library(helios_sw_testing INTERFACE)
target_include_directories(helios_sw_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_testing INTERFACE helios_sw_estimation helios_tb_seed
    opencv_imgproc opencv_calib3d)
