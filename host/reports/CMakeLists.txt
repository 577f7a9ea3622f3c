# SPDX-License-Identifier: Apache-2.0
# The reports users act on (docs/resources.md, docs/performance.md): make synth, make profile and
# make coverage write build/reports/ and regenerate the docs' generated regions from it.
add_library(helios_report_lib STATIC coverage.cpp markdown.cpp render_profile.cpp
    render_resources.cpp report_io.cpp resources.cpp)
target_include_directories(helios_report_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helios_report_lib PUBLIC nlohmann_json::nlohmann_json)
add_executable(helios_report main.cpp)
target_link_libraries(helios_report PRIVATE helios_report_lib CLI11::CLI11)
set_target_properties(helios_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

set(HELIOS_REPORTS_DIR "${CMAKE_BINARY_DIR}/reports")
set(HELIOS_DOCS_DIR "${HELIOS_ROOT}/docs")

# make synth: both families, resources.json, docs/resources.md. The manifest also names xc3s
# (FAMILY=xc3s make synth, the camera front end beside Table 2.1), which this target does not
# synthesize.
add_custom_target(synth
    COMMAND helios_report resources --synth ${HELIOS_SYNTH_DIR} --families xc7 xc4v
            --manifest ${HELIOS_SYNTH_DIR}/manifest.txt --out ${HELIOS_REPORTS_DIR}/resources.json
    COMMAND helios_report render --kind resources --in ${HELIOS_REPORTS_DIR}/resources.json
            --page ${HELIOS_DOCS_DIR}/resources.md
    VERBATIM)
add_dependencies(synth synth_xc7 synth_xc4v helios_report)

# make profile: cycles per core and for the top (helios profile), the PE plot, simulation speed
# (bench_sim), and docs/performance.md.
add_custom_target(profile
    COMMAND helios profile --out ${HELIOS_REPORTS_DIR}
    COMMAND helios_report render --kind profile --in ${HELIOS_REPORTS_DIR}/profile.json
            --page ${HELIOS_DOCS_DIR}/performance.md
    COMMAND ${HELIOS_ROOT}/scripts/plot-tm-pe ${HELIOS_REPORTS_DIR}/profile.json
            ${HELIOS_DOCS_DIR}/img/tm_cycles_per_feature.svg
    COMMAND bench_sim --benchmark_out=${HELIOS_REPORTS_DIR}/simspeed.json
            --benchmark_out_format=json
    COMMAND helios_report render --kind simspeed --in ${HELIOS_REPORTS_DIR}/simspeed.json
            --page ${HELIOS_DOCS_DIR}/performance.md
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    VERBATIM)
add_dependencies(profile helios helios_report bench_sim)

# The generator's own tests, and the CI check that each report is generated and parses: lint
# (make lint) turns its xc7 synthesis into a resources report; profile and simulation speed run
# here on their quick settings; coverage parses a merged file in test_reports.
add_executable(test_reports tests/test_reports.cpp)
target_link_libraries(test_reports PRIVATE helios_report_lib GTest::gtest_main)
gtest_discover_tests(test_reports PROPERTIES LABELS reports)

add_test(NAME reports_profile COMMAND ${HELIOS_ROOT}/scripts/check-reports profile
    $<TARGET_FILE:helios> $<TARGET_FILE:helios_report> ${HELIOS_DOCS_DIR})
add_test(NAME reports_simspeed COMMAND ${HELIOS_ROOT}/scripts/check-reports simspeed
    $<TARGET_FILE:bench_sim> $<TARGET_FILE:helios_report> ${HELIOS_DOCS_DIR})
set_tests_properties(reports_profile reports_simspeed PROPERTIES LABELS reports)

# make lint: one small core's xc7 synthesis (synth_quick), turned into a resources report and
# rendered into a copy of docs/resources.md (the docs themselves change only with make synth).
add_custom_target(lint_reports
    COMMAND helios_report resources --synth ${HELIOS_SYNTH_DIR} --families xc7
            --manifest ${HELIOS_SYNTH_DIR}/manifest-quick.txt
            --out ${HELIOS_REPORTS_DIR}/lint/resources.json
    COMMAND helios_report check --kind resources --in ${HELIOS_REPORTS_DIR}/lint/resources.json
    COMMAND ${CMAKE_COMMAND} -E copy ${HELIOS_DOCS_DIR}/resources.md
            ${HELIOS_REPORTS_DIR}/lint/resources.md
    COMMAND helios_report render --kind resources --in ${HELIOS_REPORTS_DIR}/lint/resources.json
            --page ${HELIOS_REPORTS_DIR}/lint/resources.md
    VERBATIM)
add_dependencies(lint_reports synth_quick helios_report)
add_dependencies(lint lint_reports)
