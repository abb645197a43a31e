# SPDX-License-Identifier: Apache-2.0
"""Verification tools: the SymbiYosys proofs, the mutation run and its mutant table, and coverage with its waivers."""
