# SPDX-License-Identifier: Apache-2.0
# The system top (docs/system.md): the thesis's 640x480 build with P = 3 (one PE each squaring
# with DSP48s, a block-RAM table and LUTs, docs/tm.md), SRAM latency 3, the two target colors, a
# four-slot image ring and the camera front end; its extremes of colors and FIFOs linted, and the
# build without the front end (RGB565 input only).
helios_core(helios_top DIRS system color harris tm pq camera common MODEL Vhelios_top)
helios_core(helios_top DIRS system color harris tm pq camera common
    PARAMS P=1 SQ_ROM=0 COLORS=8 PQ_N=64 LIST_FIFO_LOG2=7 STREAK_FIFO_LOG2=2 UART_FIFO_LOG2=2
    CAM_FIFO_LOG2=2)
helios_core(helios_top DIRS system color harris tm pq camera common PARAMS CAMERA=0)
