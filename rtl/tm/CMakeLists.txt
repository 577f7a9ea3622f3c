# SPDX-License-Identifier: Apache-2.0
# Template matcher. Shipped: the default build (P = 3 PEs squaring with DSP48s, a block-RAM
# table and LUTs, SRAM latency 3, an 8192-entry feature FIFO) and a small one (P = 1 with LUT
# squares, latency 1, a 16-entry FIFO that overflows on purpose in the tests). P = 2 is built for
# the cycles-per-feature table of docs/tm.md (TmCycles). The largest latency and image are
# linted. One PE of each squarer kind is synthesized for the options table of docs/tm.md.
helios_core(tm_core DIRS tm common MODEL Vtm_core)
helios_core(tm_core DIRS tm common MODEL Vtm_core_p1
    PARAMS P=1 SQ_DSP=0 SQ_ROM=0 SRAM_LAT=1 FEAT_FIFO_LOG2=4)
helios_core(tm_core DIRS tm common MODEL Vtm_core_p2 PARAMS P=2 SQ_ROM=0)
helios_core(tm_core DIRS tm common PARAMS P=8 SRAM_LAT=8)
helios_core(tm_core DIRS tm common PARAMS P=2 MAX_W=1024 MAX_H=512)
helios_core(tm_pe DIRS tm common)
helios_core(tm_pe DIRS tm common SYNTH PARAMS SQ=1)
helios_core(tm_pe DIRS tm common SYNTH PARAMS SQ=2)
# The search geometry on its own, for its test against golden::tm_area (tb/tm/test_tm_geometry.cpp).
helios_core(tm_geometry DIRS tm common MODEL Vtm_geometry)
# The per-feature search offset on its own, against golden::tm_offset (tb/tm/test_tm_predict.cpp).
helios_core(tm_predict DIRS tm common MODEL Vtm_predict)
helios_core(tm_core DIRS tm common PARAMS RING_LOG2=1)
