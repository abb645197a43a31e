# SPDX-License-Identifier: Apache-2.0
"""One module per `predstereo` subcommand, each with `register(subparsers)`."""
