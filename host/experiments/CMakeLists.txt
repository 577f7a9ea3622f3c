# SPDX-License-Identifier: Apache-2.0
# Experiments behind the figures of docs/estimation.md and docs/pq.md: the thesis's
# controlled-motion tests (section 4.4.1) on warped photographs, our chain against two OpenCV
# pipelines, and the priority queue's mismatch on sequences with known motion.
add_library(helios_experiments STATIC
    src/metrics.cpp
    src/motion.cpp
    src/pipelines.cpp
    src/pq_sequence_eval.cpp
    src/report.cpp
    src/runner.cpp
    src/scene.cpp
    src/synthetic_sequence.cpp)
target_include_directories(helios_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_experiments PUBLIC helios_sw_estimation helios_sw_pq
    helios_golden_harris helios_golden_pq helios_golden_tm opencv_core opencv_imgproc
    PRIVATE opencv_calib3d opencv_video)

# The unit tests and the shortened experiments with accuracy bounds (labels sw and pq-sw).
add_executable(test_experiments tests/test_experiments.cpp tests/test_synthetic_sequence.cpp)
target_link_libraries(test_experiments PRIVATE helios_experiments helios_data opencv_imgcodecs
    GTest::gtest_main)
gtest_discover_tests(test_experiments PROPERTIES LABELS sw DISCOVERY_TIMEOUT 30)
add_executable(test_pq_sequences tests/test_pq_sequence_mismatch.cpp)
target_link_libraries(test_pq_sequences PRIVATE helios_experiments helios_data opencv_imgcodecs
    GTest::gtest_main)
gtest_discover_tests(test_pq_sequences PROPERTIES LABELS pq-sw DISCOVERY_TIMEOUT 30)

# Built, not run by ctest: the full runs whose tables are in docs/estimation.md and docs/pq.md.
add_executable(helios_experiments_run tools/helios_experiments.cpp)
target_link_libraries(helios_experiments_run PRIVATE helios_experiments helios_data opencv_imgcodecs
    CLI11::CLI11)
set_target_properties(helios_experiments_run PROPERTIES OUTPUT_NAME helios_experiments)
add_executable(helios_sw_accuracy tools/accuracy_report.cpp)
target_link_libraries(helios_sw_accuracy PRIVATE helios_sw_tracking helios_sw_testing helios_experiments
    helios_data opencv_calib3d)
add_executable(pq_report tools/pq_report.cpp)
target_link_libraries(pq_report PRIVATE helios_experiments helios_data opencv_imgcodecs)
add_executable(helios_sw_bench bench/bench_estimation.cpp)
target_link_libraries(helios_sw_bench PRIVATE helios_sw_tracking helios_sw_link helios_sw_testing
    benchmark::benchmark)
