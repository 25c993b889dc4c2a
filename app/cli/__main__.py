"""``python -m app.cli`` runs the ``meshcoder`` command line."""

import sys

from app.cli import main

sys.exit(main())
