"""``python -m vhks`` runs the command line."""

import sys

from vhks.cli import main

sys.exit(main())
