"""Generate the furniture meshes and the floor and wall textures.

The same as `mjmultion generate-assets` (see `mjmultion generate-assets --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.generate_assets import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
