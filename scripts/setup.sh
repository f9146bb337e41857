#!/usr/bin/env bash
# Install every Debian package that building, testing and running safegym needs.
# Non-interactive and idempotent: packages already installed are skipped, and apt is not touched at all
# when nothing is missing.
set -euo pipefail

packages=(
  g++ cmake make pkg-config    # toolchain
  catch2                       # tests (Catch2 v2)
  libbenchmark-dev             # bench/
  libcli11-dev                 # the safegym command's flags
  libbox2d-dev                 # Box2D 2.4: the lunar lander and bipedal walker
  libmujoco-dev                # MuJoCo 2.2.2: the navigation suite's physics
  nlohmann-json3-dev           # --json output and result files
  libopenmpi-dev openmpi-bin   # `safegym sweep` under mpirun (and its 2-rank test)
  python3                      # bench/run_benchmarks.sh table
  libosmesa6-dev               # render/: off-screen OpenGL without a display or GPU
  libcairo2-dev libpng-dev     # render/: 2-D drawing and PNG files
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libavfilter-dev  # render/: MP4 and GIF
  ffmpeg                       # ffprobe, which the video tests use to decode what was written
  libeigen3-dev                # baselines/: the agents' neural networks
  libyaml-cpp-dev              # baselines/configs/: agent hyperparameters
  python3-dev pybind11-dev python3-numpy python3-pytest  # python/: the `import safegym` module and its tests
  python3-typing-extensions python3-cloudpickle  # python/tests: what the vendored Gymnasium imports
  python3-venv python3-setuptools python3-pip python3-wheel  # `pip install .` into a venv (python/tests)
  chromium fonts-dejavu-core   # test_leaderboard_browser: the leaderboard page in headless Chromium
  clang libclang-rt-14-dev     # scripts/test-sanitize.sh and fuzz.sh: clang's ASan, UBSan and libFuzzer (TSan: g++'s)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
