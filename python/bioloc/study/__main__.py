"""python3 -m bioloc.study: see cli.py."""

import sys

from .cli import main

sys.exit(main())
