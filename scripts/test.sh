#!/usr/bin/env bash
# Installs the dependencies, builds everything (engine, CLI, GUI, tests, benchmarks) with the `ci` preset and
# runs every test. GUI tests need an OpenGL context, so CTest runs inside a virtual X server (Xvfb, Mesa).
# Usage: scripts/test.sh            (the README's test command; .ci/run calls it)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
PRESET=${CHUTE_TEST_PRESET:-ci}
cmake --preset "$PRESET"
cmake --build --preset "$PRESET"
if [ -n "${DISPLAY:-}" ] && [ -z "${CHUTE_FORCE_XVFB:-}" ]; then
  ctest --preset "$PRESET"
else
  xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset "$PRESET"
fi
