"""Paired differences in G-SPL between evaluation rows (the ablation table).

The same as `mjmultion compare` (see `mjmultion compare --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.compare import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
