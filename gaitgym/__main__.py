"""``python -m gaitgym``: the ``gaitgym`` command line."""

import sys

from gaitgym.training.cli import main

sys.exit(main())
