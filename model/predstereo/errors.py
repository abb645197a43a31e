# SPDX-License-Identifier: Apache-2.0
"""The one exception type the command line turns into a one-line message."""


class InputError(ValueError):
    """Bad user input: a file, an image or an option the tools cannot use."""
