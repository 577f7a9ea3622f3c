# SPDX-License-Identifier: Apache-2.0
# The user-facing command: build/helios.
# The readers of external input (the --config file, INPUT), also linked by host/fuzz.
add_library(helios_cli_input STATIC run_config.cpp run_input.cpp)
target_include_directories(helios_cli_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helios_cli_input PUBLIC helios_sw_system helios_golden_color
    helios_golden_harris nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs
    opencv_videoio)

add_executable(helios
    main.cpp
    output_dir.cpp
    harris_command.cpp
    profile_command.cpp
    run_backends.cpp
    run_command.cpp
    run_output.cpp
    run_scenario.cpp)
target_link_libraries(helios PRIVATE helios_cli_input helios_tb_harris helios_tb_color helios_tb_pq helios_tb_tm
    helios_model_Vharris_core helios_model_Vrgb565_to_gray helios_model_Vcolor_path
    helios_model_Vpq_core helios_model_Vtm_core helios_model_Vtm_core_p1 helios_model_Vtm_core_p2
    helios_golden_system helios_tb_system helios_sw_system helios_experiments
    helios_data CLI11::CLI11 nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs
    opencv_videoio)
set_target_properties(helios PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The command's own contract: good input works, bad input is one line and a non-zero exit.
add_test(NAME helios_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:helios>
    ${HELIOS_VECTORS_DIR})
set_tests_properties(helios_cli PROPERTIES LABELS "harris;cli")

# `helios run` end to end (docs/run.md): inputs, modes, back ends, bad input, atomic output.
add_executable(test_helios_run tests/test_run.cpp)
target_compile_definitions(test_helios_run PRIVATE HELIOS_BINARY="$<TARGET_FILE:helios>")
target_link_libraries(test_helios_run PRIVATE helios_data nlohmann_json::nlohmann_json
    opencv_imgproc opencv_imgcodecs opencv_videoio GTest::gtest_main)
add_dependencies(test_helios_run helios)
gtest_discover_tests(test_helios_run PROPERTIES LABELS cli)

# The system issue's end-to-end check: both scenarios, golden and RTL in lockstep.
add_test(NAME helios_run_both COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_run_both.sh
    $<TARGET_FILE:helios>)
set_tests_properties(helios_run_both PROPERTIES LABELS system)
