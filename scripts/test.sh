#!/usr/bin/env bash
# The README's test command; CI runs exactly this. Installs what is missing,
# then two builds, one compiler each, both with warnings as errors
# (CMakePresets.json):
#   debug          clang, address and undefined-behaviour sanitizers, each file
#                  compiled alone, with the AVR images, the emulator and the
#                  fuzz targets; runs its tests
#   release-check  gcc -O3, the sources compiled in batches; runs its tests
#                  (every mission seed), then makes the .deb and checks it
#                  (ctest --preset package: lintian, the installed programs)
# A failed stage ends its build, not the other one. The run ends with a table
# of the stages' times, also when a stage failed.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

stage_table=()
failed=no
load_at_start="$(cut -d' ' -f1-3 /proc/loadavg)"

# CPU seconds used so far by this script's finished commands (their user and
# system time, from /proc: no subshell, whose count would start at zero).
cpu_seconds() {
  local fields
  read -r -a fields </proc/$$/stat
  echo $(( (fields[15] + fields[16]) / $(getconf CLK_TCK) ))
}

# run_stage NAME COMMAND...: runs COMMAND and notes its wall and CPU time.
run_stage() {
  local name="$1"; shift
  local start=$SECONDS cpu_start result=ok
  cpu_start="$(cpu_seconds)"
  echo "==== ${name}: $*"
  "$@" || result=FAILED
  stage_table+=("$(printf '%-26s %6d s %6d s  %s' "$name" "$((SECONDS - start))" \
                 "$(( $(cpu_seconds) - cpu_start ))" "$result")")
  if [ "$result" != ok ]; then
    failed=yes
    return 1
  fi
}

# The wall time depends on what else the machine runs: the CPU time and the
# load average beside it tell a slow machine from a slower test command.
print_stage_table() {
  echo
  echo "scripts/test.sh on $jobs cores, load average $load_at_start at the start," \
       "$(cut -d' ' -f1-3 /proc/loadavg) at the end:"
  printf '  %-26s %8s %8s  %s\n' stage wall CPU result
  printf '  %s\n' "${stage_table[@]}"
  printf '  %-26s %6d s %6d s  %s\n' total "$SECONDS" "$(cpu_seconds)" \
         "$([ "$failed" = no ] && echo ok || echo FAILED)"
}
trap print_stage_table EXIT

run_stage "packages" scripts/install-deps.sh test || exit 1

if run_stage "debug: configure" cmake --preset debug &&
   run_stage "debug: build" cmake --build --preset debug --parallel "$jobs"; then
  run_stage "debug: tests" ctest --preset debug --parallel "$jobs" || true
fi

if run_stage "release-check: configure" cmake --preset release-check &&
   run_stage "release-check: build" cmake --build --preset release-check --parallel "$jobs"; then
  run_stage "release-check: tests" ctest --preset release-check --parallel "$jobs" || true
  run_stage "release-check: .deb" ctest --preset package || true
fi

[ "$failed" = no ]
