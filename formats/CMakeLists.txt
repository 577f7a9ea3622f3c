# SPDX-License-Identifier: Apache-2.0
# The word formats and records that cross a core boundary, defined once: a header-only,
# OpenCV-free library for golden, sw, tb and host, and the RTL's localparams generated from it.
add_library(helios_formats INTERFACE)
target_include_directories(helios_formats INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(helios_formats INTERFACE cxx_std_20)

set(HELIOS_FORMATS_VH "${HELIOS_ROOT}/rtl/common/helios_formats.vh")
add_executable(helios_gen_formats_vh tools/gen_formats_vh.cpp)
target_link_libraries(helios_gen_formats_vh PRIVATE helios_formats)
# Rewrites the RTL include after a change to a format.
add_custom_target(formats-vh
    COMMAND helios_gen_formats_vh --write ${HELIOS_FORMATS_VH}
    COMMENT "formats: writing rtl/common/helios_formats.vh"
    VERBATIM)
add_test(NAME formats.VerilogIncludeMatchesDefinitions
    COMMAND helios_gen_formats_vh --check ${HELIOS_FORMATS_VH})
set_tests_properties(formats.VerilogIncludeMatchesDefinitions PROPERTIES LABELS formats)

add_executable(test_formats tests/test_formats.cpp)
target_link_libraries(test_formats PRIVATE helios_formats GTest::gtest_main)
gtest_discover_tests(test_formats PROPERTIES LABELS formats)
