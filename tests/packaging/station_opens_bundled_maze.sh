#!/usr/bin/env bash
# Usage: station_opens_bundled_maze.sh PROGRAM WORK_DIR
# Runs ronny-station with no arguments, as a new user does (offscreen, a
# screenshot after a few seconds): it must find its bundled maze beside its
# own folder (../share/ronny/mazes) and run the simulated robot there. The
# session it records names the maze, which is how this script knows.
set -euo pipefail
program="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "station_opens_bundled_maze: $*" >&2; exit 1; }

XDG_DATA_HOME="$work/data" XDG_CONFIG_HOME="$work/config" QT_QPA_PLATFORM=offscreen \
  "$program" --screenshot "$work/shot.png" --after 3 >"$work/output.txt" 2>&1 ||
  { cat "$work/output.txt"; fail "$program failed"; }
[ -s "$work/shot.png" ] || fail "no screenshot"
session=$(find "$work/data" -name '*.ronnyrec' | head -n1)
[ -n "$session" ] || fail "no session recorded: the station opened no robot"
grep -aq '^link=simulator$' "$session" || fail "the session is not the simulated robot's"
grep -aq '^link.maze=09-goal-far.txt$' "$session" || fail "the simulated robot is not in the bundled maze"
echo "station_opens_bundled_maze: $(basename "$program") ran the simulated robot in its bundled maze"
