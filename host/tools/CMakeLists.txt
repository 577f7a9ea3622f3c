# SPDX-License-Identifier: Apache-2.0
# Reproduces vectors/ from Debian's opencv-doc images (see vectors/README.md); not run by tests.
add_executable(helios_make_vectors make_vectors.cpp)
target_link_libraries(helios_make_vectors PRIVATE helios_data opencv_imgproc opencv_imgcodecs)
