# SPDX-License-Identifier: Apache-2.0
"""PredStereo: golden model, training and verification tools of the hardware predictor."""

__version__ = "0.1.0"
