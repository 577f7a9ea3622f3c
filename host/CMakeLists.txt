# SPDX-License-Identifier: Apache-2.0
# What runs only on a host, never on board: the helios command, the experiments and benchmarks
# behind docs/, and tools that reproduce the test data.
add_subdirectory(experiments)
add_subdirectory(cli)
add_subdirectory(tools)
add_subdirectory(fuzz)
add_subdirectory(reports)
