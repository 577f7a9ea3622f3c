# SPDX-License-Identifier: Apache-2.0
# Harris: the thesis's 640x480 maximum (which also runs every smaller size, set at run time), a
# build whose maximum is small and odd (17-deep line buffers, width not a multiple of 4), and the
# largest legal build without the strength stream (lint only).
helios_core(harris_core DIRS harris common MODEL Vharris_core)
helios_core(harris_core DIRS harris common MODEL Vharris_core_17x9 PARAMS WIDTH=17 HEIGHT=9)
helios_core(harris_core DIRS harris common PARAMS WIDTH=1024 HEIGHT=512 STRENGTH_EN=0)
