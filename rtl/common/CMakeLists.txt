# SPDX-License-Identifier: Apache-2.0
# Shared blocks. axis_fifo is the harness's self-test target.
helios_core(axis_fifo DIRS common MODEL Vaxis_fifo)
