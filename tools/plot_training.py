"""Plot training runs' curves (and a table of the runs).

The same as `mjmultion plot-training` (see `mjmultion plot-training --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.plot_training import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
