# SPDX-License-Identifier: Apache-2.0
"""Training the selection and confidence trees, and the paper's experiments."""
