"""Copy agents' rows from evaluation directories into another.

The same as `mjmultion merge-evals` (see `mjmultion merge-evals --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.merge_evals import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
