"""Shared helpers of the safegym Python tests (run by ctest, PYTHONPATH at the build tree's package)."""
import json
import os
import pathlib
import re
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


def sweep_ids():
    """The ids the registry-wide tests run: every registered id but the Vision ids, of which the sample that
    tests/sweep_ids.h lists (read from there, so C++ and Python sweep the same ids) stands for all."""
    import safegym
    header = (SOURCE_DIR / "tests" / "sweep_ids.h").read_text()
    sample = set(re.findall(r'"(Safety\w+Vision-v\d+)"', header))
    assert sample, "tests/sweep_ids.h lists no Vision ids"
    return [id for id in safegym.list_envs() if not safegym.spec(id).image_observation or id in sample]
