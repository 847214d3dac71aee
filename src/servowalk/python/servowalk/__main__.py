"""``python3 -m servowalk``: the servowalk command line (run, campaign)."""

import sys

from . import main

sys.exit(main())
