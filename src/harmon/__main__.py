import sys

from harmon.cli import main

sys.exit(main())
