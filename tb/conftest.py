# SPDX-License-Identifier: Apache-2.0
"""Makes tb/tb_support.py importable from every bench folder."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
