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
# The release-check build compiles at the lowest priority while the debug
# build's tests run: most of them wait for timers and pseudo-terminals and
# leave the cores idle, and they lose nothing to it when they don't. Its
# output is shown when it has ended, not mixed into the tests'.
# A failed stage ends its build, not the other one. The run ends with a table
# of the stages' times, also when a stage failed.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

stage_rows="$(mktemp)"
release_build_log="$(mktemp)"
load_at_start="$(cut -d' ' -f1-3 /proc/loadavg)"

# CPU seconds used so far by the finished commands of shell process $1 (their
# user and system time, from /proc): the script's own process, or the
# background one that runs the release-check build.
cpu_seconds() {
  local fields
  read -r -a fields <"/proc/$1/stat"
  echo $(( (fields[15] + fields[16]) / $(getconf CLK_TCK) ))
}

# run_stage NAME COMMAND...: runs COMMAND and notes its wall and CPU time in
# the table (a file: a stage may run in a background process).
run_stage() {
  local name="$1"; shift
  local start=$SECONDS shell=$BASHPID cpu_start result=ok
  cpu_start="$(cpu_seconds "$shell")"
  echo "==== ${name}: $*"
  "$@" || result=FAILED
  printf '  %-26s %6d s %6d s  %s\n' "$name" "$((SECONDS - start))" \
         "$(( $(cpu_seconds "$shell") - cpu_start ))" "$result" >>"$stage_rows"
  [ "$result" = ok ]
}

# The wall time depends on what else the machine runs: the CPU time and the
# load average beside it tell a slow machine from a slower test command.
# Stages that ran side by side overlap in wall time; the total is the run's.
print_stage_table() {
  local result=ok
  if grep -q ' FAILED$' "$stage_rows"; then result=FAILED; fi
  echo
  echo "scripts/test.sh on $jobs cores, load average $load_at_start at the start," \
       "$(cut -d' ' -f1-3 /proc/loadavg) at the end:"
  printf '  %-26s %8s %8s  %s\n' stage wall CPU result
  cat "$stage_rows"
  printf '  %-26s %6d s %6d s  %s\n' total "$SECONDS" "$(cpu_seconds $$)" "$result"
  rm -f "$stage_rows" "$release_build_log"
}

# On an early end (a stage that ends the run, Ctrl-C) the release-check build
# must not go on alone: it runs in a process group of its own.
release_build=""
end_run() {
  if [ -n "$release_build" ] && kill -0 "$release_build" 2>/dev/null; then
    kill -- "-$release_build" 2>/dev/null || true
  fi
  print_stage_table
}
trap end_run EXIT
trap 'exit 130' INT TERM

run_stage "packages" scripts/install-deps.sh test || exit 1

debug_built=no
if run_stage "debug: configure" cmake --preset debug &&
   run_stage "debug: build" cmake --build --preset debug --parallel "$jobs"; then
  debug_built=yes
fi

set -m
( run_stage "release-check: configure" cmake --preset release-check &&
  run_stage "release-check: build" nice -n 19 cmake --build --preset release-check --parallel "$jobs"
) </dev/null >"$release_build_log" 2>&1 &
release_build=$!
set +m

if [ "$debug_built" = yes ]; then
  run_stage "debug: tests" ctest --preset debug --parallel "$jobs" || true
fi

release_built=yes
wait "$release_build" || release_built=no
release_build=""
cat "$release_build_log"
if [ "$release_built" = yes ]; then
  run_stage "release-check: tests" ctest --preset release-check --parallel "$jobs" || true
  run_stage "release-check: .deb" ctest --preset package || true
fi

! grep -q ' FAILED$' "$stage_rows"
