#!/usr/bin/env bash
# Installs the dependencies, builds the optimised app and launches it on the first demo (the
# "block-free-particles" preset: a block with free grains above it, paused at 1x real time, with a caption). Extra arguments go to chute-gui,
# e.g. scripts/run.sh --preset paper-smooth-20
# Without a display (a server, CI) it runs the same scenario headless with chute-cli instead. Both build the
# Python module too (build/<preset>/python, docs/PYTHON.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  cmake --preset headless
  cmake --build --preset headless --target chute_cli chute_python
  echo "No display found: running the demo headless (output in out/demo)."
  exec build/headless/app/chute-cli --preset demo --out out/demo "$@"
fi
cmake --preset release
cmake --build --preset release --target chute_gui chute_python
exec build/release/app/chute-gui "$@"
