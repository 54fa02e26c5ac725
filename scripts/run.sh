#!/usr/bin/env bash
# The README's run command: installs what is missing, builds the release
# build and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh run
cmake --preset release -DRONNY_BUILD_TESTS=OFF -DRONNY_BUILD_AVR=OFF -DRONNY_BUILD_FUZZ=OFF \
      -DRONNY_BUILD_BENCHMARKS=OFF
cmake --build --preset release --parallel "$(nproc)"
# The ground station on the built-in simulated robot (a bundled maze) unless
# arguments name a port (--port PATH). With no display it runs offscreen and
# writes ronny-station-screenshot.png instead of opening a window.
exec build/release/bin/ronny-station "$@"
