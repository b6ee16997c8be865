"""``python -m hairline`` runs the command line (hairline.cli)."""

import sys

from .cli import main

sys.exit(main())
