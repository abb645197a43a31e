# SPDX-License-Identifier: Apache-2.0
"""cocotb bench components (bus drivers, memory models, monitors, stimulus) and the pytest helpers every bench in tb/ runs through."""
