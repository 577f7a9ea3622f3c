# SPDX-License-Identifier: Apache-2.0
# The co-simulation harness (tb/harness) and each RTL area's tests against its golden models.
add_subdirectory(harness)
add_subdirectory(harris)
add_subdirectory(pq)
add_subdirectory(tm)
add_subdirectory(color)
add_subdirectory(camera)
add_subdirectory(system)
add_subdirectory(bench)
