# SPDX-License-Identifier: Apache-2.0
# The on-board software, what the PowerPC ran, one library per area. Nothing here reads files
# or draws pictures: that is host/.
add_subdirectory(estimation)
add_subdirectory(tracking)
add_subdirectory(link)
add_subdirectory(color)
add_subdirectory(pq)
add_subdirectory(system)
add_subdirectory(testing)
