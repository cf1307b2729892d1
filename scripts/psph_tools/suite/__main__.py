"""python -m psph_tools.suite: the scripts/suite command (cli.py)."""
from psph_tools.suite.cli import main

raise SystemExit(main())
