"""``python -m softgrasp_rs.cli``: the ``softgrasp`` command line."""

import sys

from softgrasp_rs.cli import main

sys.exit(main())
