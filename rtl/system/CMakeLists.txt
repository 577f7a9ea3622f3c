# SPDX-License-Identifier: Apache-2.0
# The system top (docs/system.md): the thesis's 640x480 build with P = 4, SRAM latency 3 and the
# two target colors, and a small build for the fault and register tests.
helios_core(helios_top DIRS system color harris tm pq common MODEL Vhelios_top)
