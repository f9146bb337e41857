"""`pip install .` as docs/python.md gives it, into a scratch venv made with --system-site-packages (Debian's
numpy, setuptools and wheel; nothing downloaded): the installed package imports from the venv, loads the project
libraries installed beside its module (not the build tree's), and runs an env. The CMake build is the test's own
build tree (SAFEGYM_BUILD_DIR), so only what changed is rebuilt."""
import os
import pathlib
import subprocess
import sys

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


def test_pip_install_into_a_venv(tmp_path):
    cli = os.environ.get("SAFEGYM_CLI")
    if not cli:
        pytest.skip("SAFEGYM_CLI is not set (ctest sets it): no build tree to install from")
    build_dir = pathlib.Path(cli).resolve().parents[1]
    venv = tmp_path / "venv"
    made = subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], capture_output=True,
                          text=True)
    if made.returncode != 0:
        pytest.skip(f"python3 -m venv failed (scripts/setup.sh installs python3-venv): {made.stderr.strip()}")
    environment = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    environment["SAFEGYM_BUILD_DIR"] = str(build_dir)
    installed = subprocess.run([str(venv / "bin" / "pip"), "install", "--no-build-isolation", "--no-deps",
                                "--no-index", str(SOURCE_DIR)], capture_output=True, text=True, env=environment)
    assert installed.returncode == 0, installed.stdout + installed.stderr
    probe = ("import safegym\n"
             "env = safegym.make('SafetyPointGoal1-v0')\n"
             "obs, info = env.reset(seed=0)\n"
             "print(safegym.__file__)\n"
             "print(obs.shape[0], env.render(width=16, height=16).shape)\n"
             "print([line.split()[-1] for line in open('/proc/self/maps') if 'libsafegym' in line][0])\n")
    ran = subprocess.run([str(venv / "bin" / "python"), "-c", probe], capture_output=True, text=True, cwd=tmp_path,
                         env=environment)
    assert ran.returncode == 0, ran.stderr
    module_file, shapes, library = ran.stdout.splitlines()
    assert pathlib.Path(module_file).is_relative_to(venv)
    assert shapes == "60 (16, 16, 3)"
    assert pathlib.Path(library).is_relative_to(venv), "the module loaded the build tree's library, not its own"
