# SPDX-License-Identifier: Apache-2.0
# Camera front end (docs/camera.md): the MT9V022 sensor model, and each core against its golden
# model (demosaicer, balance and packer, sensor interface, the whole chain).
add_library(helios_tb_camera STATIC sensor_model.cpp)
target_include_directories(helios_tb_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helios_tb_camera PUBLIC helios_tb helios_golden_camera)

add_executable(test_camera_rtl
    test_camera_demosaic.cpp
    test_camera_pack.cpp
    test_camera_sensor.cpp
    test_camera_front.cpp)
target_link_libraries(test_camera_rtl PRIVATE helios_tb_camera helios_tb_gtest helios_camera_scenes
    helios_model_Vcamera_demosaic helios_model_Vcamera_demosaic8 helios_model_Vcamera_demosaic_17x9
    helios_model_Vcamera_balance helios_model_Vcamera_rgb565
    helios_model_Vcamera_sensor_if helios_model_Vcamera_sensor_if_small
    helios_model_Vcamera_front helios_model_Vcamera_front8)
gtest_discover_tests(test_camera_rtl NO_PRETTY_VALUES PROPERTIES LABELS camera DISCOVERY_TIMEOUT 60)
