# SPDX-License-Identifier: Apache-2.0
# Camera front end (docs/camera.md). Default builds take the MT9V022's full 752x480 array at 10 bits;
# the tests also run an 8-bit demosaicer (the OpenCV agreement through the RTL), a demosaicer whose
# maximum is small and odd (17-deep line buffer), a small sensor interface with a 4-entry FIFO (the
# overflow tests) and the whole chain at 8 bits; the extremes of every parameter are linted.
helios_core(camera_sensor_if DIRS camera common MODEL Vcamera_sensor_if)
helios_core(camera_sensor_if DIRS camera common MODEL Vcamera_sensor_if_small
    PARAMS WIDTH=16 HEIGHT=8 FIFO_DEPTH_LOG2=2)
helios_core(camera_sensor_if DIRS camera common PARAMS WIDTH=1 HEIGHT=1 DATA_W=8 FIFO_DEPTH_LOG2=2)
helios_core(camera_sensor_if DIRS camera common PARAMS WIDTH=1024 HEIGHT=1021 FIFO_DEPTH_LOG2=10)
helios_core(camera_demosaic DIRS camera common MODEL Vcamera_demosaic)
helios_core(camera_demosaic DIRS camera common MODEL Vcamera_demosaic8 PARAMS DATA_W=8)
helios_core(camera_demosaic DIRS camera common MODEL Vcamera_demosaic_17x9 PARAMS WIDTH=17 HEIGHT=9)
helios_core(camera_demosaic DIRS camera common PARAMS WIDTH=3 HEIGHT=3 DATA_W=16)
helios_core(camera_demosaic DIRS camera common PARAMS WIDTH=1024 HEIGHT=1021 DATA_W=16)
helios_core(camera_balance DIRS camera common MODEL Vcamera_balance)
helios_core(camera_balance DIRS camera common PARAMS DATA_W=8)
helios_core(camera_balance DIRS camera common PARAMS DATA_W=16)
helios_core(camera_rgb565 DIRS camera common MODEL Vcamera_rgb565)
helios_core(camera_rgb565 DIRS camera common PARAMS DATA_W=8)
helios_core(camera_rgb565 DIRS camera common PARAMS DATA_W=16)
helios_core(camera_front DIRS camera common MODEL Vcamera_front)
helios_core(camera_front DIRS camera common MODEL Vcamera_front8 PARAMS WIDTH=640 HEIGHT=480 DATA_W=8)
