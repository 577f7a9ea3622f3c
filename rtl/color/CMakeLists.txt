# SPDX-License-Identifier: Apache-2.0
# Colour cores: RGB565 to gray (the Harris input) and the HSV path of thesis 5.3. The threshold and
# the streak finder are verilated at their largest colour count (8; the default 2 is covered by
# color_path), and the whole path as the thesis used it (2 colours, 640x480).
helios_core(rgb565_to_gray DIRS color common MODEL Vrgb565_to_gray)
helios_core(rgb565_to_hsv DIRS color common MODEL Vrgb565_to_hsv)
helios_core(hsv_threshold DIRS color common)
helios_core(hsv_threshold DIRS color common MODEL Vhsv_threshold8 PARAMS COLORS=8)
helios_core(hsv_threshold DIRS color common PARAMS COLORS=1)
helios_core(streak_finder DIRS color common)
helios_core(streak_finder DIRS color common MODEL Vstreak_finder8 PARAMS COLORS=8)
helios_core(streak_finder DIRS color common PARAMS COLORS=1 WIDTH=2 HEIGHT=1 FIFO_DEPTH_LOG2=2)
helios_core(streak_finder DIRS color common PARAMS COLORS=8 WIDTH=1024 HEIGHT=512 FIFO_DEPTH_LOG2=10)
helios_core(color_path DIRS color common MODEL Vcolor_path)
helios_core(color_path DIRS color common PARAMS COLORS=8)
