# SPDX-License-Identifier: Apache-2.0
# The word formats and records that cross a core boundary, defined once: a header-only,
# OpenCV-free library for golden, sw, tb and host, and the RTL's localparams generated from it.
add_library(helios_formats INTERFACE)
target_include_directories(helios_formats INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(helios_formats INTERFACE cxx_std_20)

# rtl/common/helios_formats.vh, rtl/system/helios_regs.vh and docs/registers.md are generated
# from these headers and committed; the test fails when they drift apart.
add_executable(helios_gen_formats tools/gen_formats.cpp)
target_link_libraries(helios_gen_formats PRIVATE helios_formats)
add_custom_target(formats-generated
    COMMAND helios_gen_formats --write ${HELIOS_ROOT}
    COMMENT "formats: writing the RTL includes and docs/registers.md"
    VERBATIM)
add_test(NAME formats.GeneratedFilesMatchDefinitions
    COMMAND helios_gen_formats --check ${HELIOS_ROOT})
set_tests_properties(formats.GeneratedFilesMatchDefinitions PROPERTIES LABELS formats)

add_executable(test_formats tests/test_formats.cpp)
target_link_libraries(test_formats PRIVATE helios_formats GTest::gtest_main)
gtest_discover_tests(test_formats PROPERTIES LABELS formats)
