# SPDX-License-Identifier: Apache-2.0
# The on-board main loop and the device interface it drives: one software, two back ends (the
# verilated system top in tb/system, the golden models in golden/system).
add_library(helios_sw_system INTERFACE)
target_include_directories(helios_sw_system INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_sw_system INTERFACE helios_formats helios_sw_color)
