# SPDX-License-Identifier: Apache-2.0
# Template matcher: the default build (P = 4 PEs, SRAM latency 3, a 4096-entry feature FIFO), a
# small one (P = 1, latency 1, a 16-entry FIFO that overflows on purpose in the tests), and P = 2
# and P = 8 for the cycles-per-feature table of docs/tm.md (TmCycles); the largest latency and
# image are linted. Only the default is synthesized (make synth): a tm_core run takes Yosys about
# ten minutes; add SYNTH to a variant for its row in docs/resources.md.
helios_core(tm_core DIRS tm common MODEL Vtm_core)
helios_core(tm_core DIRS tm common MODEL Vtm_core_p1 PARAMS P=1 SRAM_LAT=1 FEAT_FIFO_LOG2=4)
helios_core(tm_core DIRS tm common MODEL Vtm_core_p2 PARAMS P=2)
helios_core(tm_core DIRS tm common MODEL Vtm_core_p8 PARAMS P=8)
helios_core(tm_core DIRS tm common PARAMS P=8 SRAM_LAT=8)
helios_core(tm_core DIRS tm common PARAMS P=2 MAX_W=1024 MAX_H=512)
# The search geometry on its own, for its test against golden::tm_area (tb/tm/test_tm_geometry.cpp).
helios_core(tm_geometry DIRS tm common MODEL Vtm_geometry)
# The per-feature search offset on its own, against golden::tm_offset (tb/tm/test_tm_predict.cpp).
helios_core(tm_predict DIRS tm common MODEL Vtm_predict)
helios_core(tm_core DIRS tm common PARAMS RING_LOG2=1)
