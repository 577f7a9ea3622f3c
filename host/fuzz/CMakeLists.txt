# SPDX-License-Identifier: Apache-2.0
# libFuzzer harnesses for every parser of external input (docs/robustness.md). With HELIOS_FUZZ
# (clang, make fuzz) each is a libFuzzer binary; otherwise each is built with replay_main.cpp
# and runs its seed corpus, crashes found included, as a ctest (label fuzz).
set(helios_fuzz_targets
    "link_stream|helios_sw_link"
    "pq_lists|helios_sw_pq"
    "streak_words|helios_sw_color"
    "config|helios_cli_input"
    "image_input|helios_cli_input"
    "calibration|helios_sw_tracking"
    "pair_words|helios_formats")
foreach(t IN LISTS helios_fuzz_targets)
    string(REPLACE "|" ";" t "${t}")
    list(GET t 0 name)
    list(GET t 1 lib)
    set(exe fuzz_${name})
    if(HELIOS_FUZZ)
        add_executable(${exe} fuzz_${name}.cpp)
        target_compile_options(${exe} PRIVATE -fsanitize=fuzzer)
        target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    else()
        add_executable(${exe} fuzz_${name}.cpp replay_main.cpp)
        add_test(NAME fuzz.${name} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
        set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
    endif()
    target_link_libraries(${exe} PRIVATE ${lib})
    list(APPEND helios_fuzz_exes ${exe})
endforeach()
add_custom_target(fuzz-targets DEPENDS ${helios_fuzz_exes})
