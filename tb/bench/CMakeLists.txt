# SPDX-License-Identifier: Apache-2.0
# Simulation speed (docs/performance.md): bench_sim runs each core bare, through the harness, with
# and without FST, and under Icarus Verilog on the same stimulus (make profile).
set(HELIOS_ICARUS_DIR "${CMAKE_BINARY_DIR}/icarus")
file(MAKE_DIRECTORY "${HELIOS_ICARUS_DIR}")
set(icarus_vvps "")
foreach(spec "harris_core:harris,common" "rgb565_to_gray:color,common" "color_path:color,common")
    string(REPLACE ":" ";" parts "${spec}")
    list(GET parts 0 core)
    list(GET parts 1 dirs_csv)
    string(REPLACE "," ";" dirs "${dirs_csv}")
    set(files "")
    set(incs "")
    foreach(d ${dirs})
        file(GLOB dir_v CONFIGURE_DEPENDS ${HELIOS_RTL_DIR}/${d}/*.v)
        list(APPEND files ${dir_v})
        list(APPEND incs -I${HELIOS_RTL_DIR}/${d})
        file(GLOB dir_vh CONFIGURE_DEPENDS ${HELIOS_RTL_DIR}/${d}/*.vh)
        list(APPEND files ${dir_vh})
    endforeach()
    set(vfiles ${files})
    list(FILTER vfiles INCLUDE REGEX "\\.v$")
    set(vvp "${HELIOS_ICARUS_DIR}/${core}_tb.vvp")
    add_custom_command(OUTPUT "${vvp}"
        COMMAND ${HELIOS_IVERILOG} -g2005 -Wall -Wno-timescale -Wno-sensitivity-entire-array
                -o "${vvp}" ${incs} -s ${core}_tb ${CMAKE_CURRENT_SOURCE_DIR}/../icarus/${core}_tb.v
                ${vfiles}
        DEPENDS ${files} ${CMAKE_CURRENT_SOURCE_DIR}/../icarus/${core}_tb.v
        COMMENT "iverilog: ${core}_tb"
        VERBATIM)
    list(APPEND icarus_vvps "${vvp}")
endforeach()
add_custom_target(icarus_benches DEPENDS ${icarus_vvps})

add_executable(bench_sim bench_sim.cpp)
target_compile_definitions(bench_sim PRIVATE HELIOS_ICARUS_DIR="${HELIOS_ICARUS_DIR}")
target_link_libraries(bench_sim PRIVATE helios_tb_harris helios_tb_color helios_tb_tm
    helios_tb_system helios_model_Vharris_core helios_model_Vrgb565_to_gray
    helios_model_Vcolor_path helios_model_Vtm_core helios_model_Vhelios_top benchmark::benchmark
    opencv_imgproc)
add_dependencies(bench_sim icarus_benches)

# ctest: Icarus and Verilator agree on every output beat of the benches above (label icarus).
add_executable(test_icarus test_icarus.cpp)
target_compile_definitions(test_icarus PRIVATE HELIOS_ICARUS_DIR="${HELIOS_ICARUS_DIR}")
target_link_libraries(test_icarus PRIVATE helios_verilator_rt helios_model_Vharris_core
    helios_model_Vrgb565_to_gray helios_model_Vcolor_path GTest::gtest_main)
add_dependencies(test_icarus icarus_benches)
gtest_discover_tests(test_icarus PROPERTIES LABELS icarus)
