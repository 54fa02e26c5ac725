#!/usr/bin/env bash
# Usage: build_release.sh SOURCE_DIR BUILD_DIR C_COMPILER CXX_COMPILER [build-only]
# The README's release build in a build folder of its own, with the given
# compilers and warnings as errors: configure the release preset (tests on),
# build everything, run its tests (but the package check: the build that
# runs this test checks the package of its gcc release build once). With
# "build-only" the tests are built but not run: one compiler's run of the
# same tests is enough, and CI time is short.
set -euo pipefail
source="$1"; build="$2"; cc="$3"; cxx="$4"; mode="${5:-build-and-test}"
jobs="$(nproc)"
cd "$source"
# The AVR images and the fuzz targets do not depend on the host compiler:
# the build that runs this test makes and checks them. This build must not
# start release builds of its own. Link-time optimisation only changes how
# the simulator is linked (the pinned mission streams hold either way) and
# costs minutes of every CI run: off here. The sources are compiled together
# in batches (a unity build): Qt's and GoogleTest's headers are parsed once
# per batch, not once per file, which halves this build's CPU time. Each file
# alone is compiled by the build that runs this test, so a file that misses
# an include still fails there; a name defined twice in one folder's files
# fails here (give it a file-specific name).
cmake --preset release -B "$build" -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
      -DRONNY_WERROR=ON -DRONNY_BUILD_AVR=OFF -DRONNY_BUILD_FUZZ=OFF -DRONNY_TEST_RELEASE_BUILDS=OFF \
      -DRONNY_LTO=OFF -DCMAKE_UNITY_BUILD=ON
cmake --build "$build" --parallel "$jobs"
if [[ "$mode" == build-only ]]; then
  exit 0
fi
# Not the package check (see above), nor the 2-minute soak: a test of the
# station's memory over time, which the sanitizer build runs (it would be the
# longest test here by far).
ctest --test-dir "$build" --output-on-failure --parallel "$jobs" --exclude-regex '^(packaging\.deb|bench\.soak_short)$'
