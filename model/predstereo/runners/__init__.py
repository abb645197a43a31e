# SPDX-License-Identifier: Apache-2.0
"""Building and running simulations: the cocotb runner, predstereo_top for the command line and benchmarks, and the gate-level run."""
