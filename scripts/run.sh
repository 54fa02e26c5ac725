#!/usr/bin/env bash
# The README's run command: installs what is missing, builds the release
# build and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh run
cmake --preset release -DRONNY_BUILD_TESTS=OFF -DRONNY_BUILD_AVR=OFF -DRONNY_BUILD_FUZZ=OFF \
      -DRONNY_BUILD_BENCHMARKS=OFF
cmake --build --preset release --parallel "$(nproc)"
# Until the ground station lands, the main job decodes the bundled sample
# stream of a robot session (one JSON object per message and per error).
exec build/release/app/cli/ronny decode resources/samples/robot-to-pc.bin
