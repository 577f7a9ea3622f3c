# SPDX-License-Identifier: Apache-2.0
# Bit-exact C++ golden models, one area per RTL area, written from docs/ (never from the RTL),
# with their checks against hand-computed cases and OpenCV; system is the whole top's frame
# from them, the golden back end of the on-board software.
add_subdirectory(harris)
add_subdirectory(color)
add_subdirectory(pq)
add_subdirectory(tm)
add_subdirectory(camera)
add_subdirectory(system)
