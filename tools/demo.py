"""Generate an apartment and render RGB / depth / labels from a view in each room.

The same as `mjmultion demo` (see `mjmultion demo --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.demo import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
