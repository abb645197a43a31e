"""Simulation support: building and running cocotb benches, and the bus components they share."""
