#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test and run.
# Idempotent: apt-get install -y on already-installed packages is a no-op.
# Used by the README's commands and by .ci/run, so the list lives only here.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # engine (libsqlite3: the sweep results database, docs/SWEEPS.md)
  libeigen3-dev nlohmann-json3-dev libcli11-dev libsqlite3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer and the sanitizer runtimes
  clang-14 libclang-rt-14-dev
  # the C++ format check (scripts/check-format.sh, .clang-format)
  clang-format-14
  # GUI (Qt 6.4 on Debian 12)
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6openglwidgets6 qt6-charts-dev qt6-svg-dev
  libgl1-mesa-dev libglx-mesa0 libgl1-mesa-dri
  qt6-qpa-plugins
  # GUI video recording (ui/video_encoder.cpp): FFmpeg's libraries; ffmpeg for ffprobe in the tests
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev ffmpeg
  # reproduction pictures: SVG -> PNG rendered in-process by librsvg + cairo (engine/study, pkg-config);
  # librsvg2-bin (rsvg-convert) only for the benchmark plot's optional PNG (BENCHMARKS.md)
  librsvg2-dev libcairo2-dev librsvg2-bin
  # GUI tests and screenshots run under a virtual X server
  xvfb xauth
  # the GUI stress (scripts/gui_stress.sh, not in CI): keys and mouse through XTEST, window types and states
  xdotool x11-utils
  # cross-validation against LAMMPS, and running exported decks with MPI
  lammps openmpi-bin
  # benchmark plot (tests/bench/plot_side_by_side.py, standard library only)
  python3
  # the Python module chute (app/python, docs/PYTHON.md): built with pybind11 for Debian's python3, tested
  # with pytest; pandas for DataFrames, matplotlib for the examples in docs/examples/python and for the
  # regime studies' phase diagrams (scripts/regimes/*.py: sqlite3 from the standard library + matplotlib)
  python3-dev pybind11-dev python3-numpy python3-pytest python3-pandas python3-matplotlib
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${PACKAGES[@]}"
