import sys

from fixedgl.cli import main

sys.exit(main())
