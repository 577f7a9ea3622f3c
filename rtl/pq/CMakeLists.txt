# SPDX-License-Identifier: Apache-2.0
# Priority queue: the thesis's 20 entries on the Harris word, and a small build (4 entries, 16-bit
# words with 6-bit x and 5-bit y) where capacity, wrap-free maximum distances and ties are cheap to
# reach; the extremes of every parameter are linted.
helios_core(pq_core DIRS pq common MODEL Vpq_core)
helios_core(pq_core DIRS pq common MODEL Vpq_core_n4 PARAMS N=4 S_W=5 X_W=6 Y_W=5)
helios_core(pq_core DIRS pq common PARAMS N=1)
helios_core(pq_core DIRS pq common PARAMS N=64)
helios_core(pq_core DIRS pq common PARAMS N=3 S_W=32 X_W=16 Y_W=16)
helios_core(pq_core DIRS pq common PARAMS N=2 S_W=1 X_W=1 Y_W=1)
