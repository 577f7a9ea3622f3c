# SPDX-License-Identifier: Apache-2.0
# Shared blocks. axis_fifo is the harness's self-test target.
helios_core(axis_fifo DIRS common MODEL Vaxis_fifo)
# The widest loss a cycle (2^23 - 1 words) takes the 24-bit count to its limit in three cycles:
# the saturation no core's flood gets near (tests OverflowCounter.* in tb/harness).
helios_core(overflow_counter DIRS common MODEL Voverflow_counter_w23 PARAMS LOST_W=23)

# The stream-rule proofs (scripts/formal, docs/robustness.md): one ctest per job, seconds each
# (the two streak_finder jobs: minutes);
# FORMAL_QUICK runs the BMC of those with a depth of their own shallow (`make formal`: full depth).
execute_process(COMMAND ${PROJECT_SOURCE_DIR}/scripts/formal --list
    OUTPUT_VARIABLE helios_formal_jobs OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REPLACE "\n" ";" helios_formal_jobs "${helios_formal_jobs}")
foreach(job IN LISTS helios_formal_jobs)
    add_test(NAME formal.${job} COMMAND ${PROJECT_SOURCE_DIR}/scripts/formal ${job})
    set_tests_properties(formal.${job} PROPERTIES LABELS formal TIMEOUT 600
        ENVIRONMENT "FORMAL_DIR=${PROJECT_BINARY_DIR}/formal;FORMAL_QUICK=1")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/formal)
