# SPDX-License-Identifier: Apache-2.0
"""Simulation support: building and running cocotb benches, and the bus components they share."""
