"""``python -m fixedgl.conformance``: the same as ``python -m fixedgl conformance``."""

import sys

from fixedgl.conformance.cli import main

sys.exit(main())
