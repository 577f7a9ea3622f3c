# SPDX-License-Identifier: Apache-2.0
# The RTL areas; each registers its tops and parameter variants with helios_core()
# (cmake/HeliosRtl.cmake): verilated models, lint and synthesis all come from those calls.
add_subdirectory(common)
add_subdirectory(harris)
add_subdirectory(pq)
add_subdirectory(tm)
add_subdirectory(color)
add_subdirectory(camera)
add_subdirectory(system)
helios_rtl_targets()
