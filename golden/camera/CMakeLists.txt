# SPDX-License-Identifier: Apache-2.0
# Golden models of the camera front end (docs/camera.md): mosaicing, demosaicing, colour balance,
# RGB565 packing, the demosaicer's framing and the sensor interface; checked against hand-computed
# cases and OpenCV's demosaicing.
add_library(helios_golden_camera STATIC
    src/camera.cpp
    src/demosaic_stream.cpp
    src/sensor_if.cpp)
target_include_directories(helios_golden_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helios_golden_camera PUBLIC helios_formats opencv_core)
target_link_libraries(helios_golden_camera PRIVATE opencv_imgproc)

# The camera tests' inputs (photographs as raw Bayer frames, noise, OpenCV's demosaicing), shared
# by these tests and the RTL tests of tb/camera; header-only, no Verilator.
add_library(helios_camera_scenes INTERFACE)
target_include_directories(helios_camera_scenes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(helios_camera_scenes INTERFACE helios_golden_camera helios_data opencv_imgproc
    opencv_imgcodecs)

add_executable(test_golden_camera
    tests/test_camera.cpp
    tests/test_camera_stream.cpp
    tests/test_opencv_demosaic.cpp)
target_link_libraries(test_golden_camera PRIVATE helios_camera_scenes helios_golden_color
    GTest::gtest_main)
gtest_discover_tests(test_golden_camera PROPERTIES LABELS camera-golden)
