"""Ship a trained run's policy into assets/policies with its documents.

The same as `mjmultion ship-policy` (see `mjmultion ship-policy --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.ship_policy import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
