# SPDX-License-Identifier: Apache-2.0
# Helios Vision: RTL models (Verilator), golden models, harness, software and tools.
cmake_minimum_required(VERSION 3.25)
project(helios_vision LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT})
# Each target links the OpenCV modules it uses by name (opencv_core, opencv_imgproc, ...).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d video features2d)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

enable_testing()
include(GoogleTest)
include(cmake/HeliosRtl.cmake)

# The one definition of where test data lives: the shipped vectors, Debian's opencv-doc samples
# (installed by scripts/install-deps) and docs/ (for tests that check a doc file against the
# design). Link helios_data to see them as HELIOS_VECTORS_DIR, HELIOS_OPENCV_SAMPLE_DATA and
# HELIOS_DOCS_DIR.
set(HELIOS_VECTORS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/vectors")
set(HELIOS_OPENCV_SAMPLE_DATA "/usr/share/doc/opencv-doc/examples/data" CACHE PATH
    "Directory of OpenCV's sample data (left_intrinsics.yml, sample images)")
add_library(helios_data INTERFACE)
target_compile_definitions(helios_data INTERFACE
    HELIOS_VECTORS_DIR="${HELIOS_VECTORS_DIR}"
    HELIOS_OPENCV_SAMPLE_DATA="${HELIOS_OPENCV_SAMPLE_DATA}"
    HELIOS_DOCS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/docs")

add_compile_options(-Wall -Wextra)

# make sanitize (docs/robustness.md): AddressSanitizer and UndefinedBehaviorSanitizer on every
# target, in their own build directory; any report aborts the test that made it.
option(HELIOS_SANITIZE "Build everything with ASan + UBSan" OFF)
if(HELIOS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# make fuzz (docs/robustness.md): clang's libFuzzer harnesses of host/fuzz, with ASan and UBSan
# on everything they link.
option(HELIOS_FUZZ "Build host/fuzz as libFuzzer binaries (clang)" OFF)
if(HELIOS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layers, in the order their dependencies run: formats is used by every other layer, rtl by tb,
# golden by tb and host, sw by host; host holds what never runs on board (the CLI, experiments).
add_subdirectory(formats)
add_subdirectory(rtl)
add_subdirectory(golden)
add_subdirectory(tb)
add_subdirectory(sw)
add_subdirectory(host)

# make mutate's catalogue still applies to the code: every original text occurs exactly once.
add_test(NAME mutate_catalogue COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mutate check)
set_tests_properties(mutate_catalogue PROPERTIES LABELS mutate)
