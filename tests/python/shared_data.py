"""Where the tests find ../shared/data (the real hair files): inside the repository, beside it,
or at the development machine's /work/shared/data."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def find_data(*names):
    """The first of those directories that holds every named file, or None."""
    for d in (ROOT / "shared" / "data", ROOT.parent / "shared" / "data", Path("/work/shared/data")):
        if all((d / name).exists() for name in names):
            return d
    return None


def needs(data):
    """A skip mark for the tests that need the files find_data found (data None: not found)."""
    return pytest.mark.skipif(data is None, reason="shared/data hair files not found")
