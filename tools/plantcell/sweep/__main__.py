"""``python3 -m plantcell.sweep``: see :mod:`plantcell.sweep.cli`."""

import sys

from .cli import main

sys.exit(main())
