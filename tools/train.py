"""Train a learned long-term-goal policy with SAC; the same as `mjmultion train` (see `mjmultion train --help`)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.train import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
