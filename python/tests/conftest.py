"""Shared helpers of the safegym Python tests (run by ctest, PYTHONPATH at the build tree's package)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    """Run the `safegym` command (SAFEGYM_CLI, set by ctest) and parse its --json output."""
    program = os.environ.get("SAFEGYM_CLI", str(SOURCE_DIR / "build" / "apps" / "safegym"))
    if not os.path.exists(program):
        pytest.skip(f"the safegym command is not built ({program})")

    def run(*args):
        return json.loads(subprocess.run([program, *args, "--json"], check=True, capture_output=True,
                                         text=True).stdout)
    return run


def zero_action(space):
    """The `zero` agent's action: index 0, or 0 clipped into the box."""
    import numpy as np
    if hasattr(space, "n"):
        return 0
    return np.clip(np.zeros(space.shape), space.low, space.high)
