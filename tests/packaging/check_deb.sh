#!/usr/bin/env bash
# Usage: check_deb.sh BUILD_DIR WORK_DIR VERSION SOURCE_DIR [OTHER_BUILD_DIR...]
# The .deb as a user gets it, from a release build: built with CPack, its file
# list and dependencies checked, lintian run on it, unpacked into a folder
# named for what it is, searched for paths of the build machine, both programs
# run from there, and the desktop and AppStream files validated.
set -euo pipefail
build="$1"; work="$2"; version="$3"; source="$4"; shift 4
unpacked="$work/unpacked-package"
rm -rf "$work"; mkdir -p "$unpacked"
here="$(cd "$(dirname "$0")" && pwd)"

fail() { echo "check_deb: $*" >&2; exit 1; }

(cd "$build" && cpack -G "DEB;TGZ" -B "$work" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/*.deb | head -n1)
[ -f "$deb" ] || fail "no .deb produced"
echo "package: $(basename "$deb")"
tgz=$(ls "$work"/*.tar.gz | head -n1)
[ -f "$tgz" ] || fail "no .tar.gz produced"
tar -tzf "$tgz" >"$work/archive.txt"
for name in bin/ronny bin/ronny-station share/applications/org.ronnyrobot.Station.desktop; do
  grep -q "/$name\$" "$work/archive.txt" || fail "missing from the .tar.gz: $name"
done
echo "archive: $(basename "$tgz")"

dpkg-deb -c "$deb" | awk '{print $6}' | sed 's#^\./#/#' >"$work/files.txt"
expect=(
  /usr/bin/ronny
  /usr/bin/ronny-station
  /usr/share/applications/org.ronnyrobot.Station.desktop
  /usr/share/metainfo/org.ronnyrobot.Station.metainfo.xml
  /usr/share/icons/hicolor/scalable/apps/ronny-station.svg
  /usr/share/man/man1/ronny.1.gz
  /usr/share/man/man1/ronny-station.1.gz
  /usr/share/doc/ronny-station/copyright
  /usr/share/doc/ronny-station/changelog.gz
  /usr/share/ronny/recordings/sample-session.ronnyrec
  /usr/share/ronny/samples/robot-to-pc.bin
  /usr/share/ronny/robots/nominal.txt
  /usr/share/ronny/robots/2015-measured.txt
)
for size in 16 24 32 48 64 128 256; do
  expect+=("/usr/share/icons/hicolor/${size}x${size}/apps/ronny-station.png")
done
for path in "${expect[@]}"; do
  grep -qx "$path" "$work/files.txt" || fail "missing from the package: $path"
done
mazes=$(grep -c '^/usr/share/ronny/mazes/.*\.txt$' "$work/files.txt" || true)
[ "$mazes" -ge 12 ] || fail "only $mazes mazes in the package (want at least 12)"

depends=$(dpkg-deb -f "$deb" Depends)
echo "depends: $depends"
echo "$depends" | grep -q 'libqt6widgets6' || fail "Depends lacks the Qt widgets library"
echo "$depends" | grep -q 'libqt6serialport6' || fail "Depends lacks the Qt serial port library"
if echo "$depends" | grep -Eq 'lib(asan|ubsan|tsan|lsan)'; then
  fail "Depends names a sanitizer library: the package is not a release build"
fi

# Lintian's errors fail the check; its warnings are shown.
lintian --fail-on error "$deb" 2>&1 | tee "$work/lintian.txt" ||
  fail "lintian reports errors"
echo "lintian: $(grep -c '^E:' "$work/lintian.txt" || true) errors, $(grep -c '^W:' "$work/lintian.txt" || true) warnings"

dpkg-deb -x "$deb" "$unpacked"
# Nothing installed may name the source tree or a build tree: the programs
# find their data through the install layout alone.
for dir in "$source" "$build" "$@"; do
  if grep -rlF "$dir" "$unpacked" >"$work/paths.txt"; then
    cat "$work/paths.txt"
    fail "installed files name $dir"
  fi
done
echo "paths: no installed file names the source or a build folder"

out=$("$unpacked/usr/bin/ronny" --version)
[ "$out" = "ronny $version" ] || fail "ronny --version said: $out"
out=$(QT_QPA_PLATFORM=offscreen "$unpacked/usr/bin/ronny-station" --version)
echo "$out" | grep -q "$version" || fail "ronny-station --version said: $out"
"$here/station_opens_bundled_maze.sh" "$unpacked/usr/bin/ronny-station" "$work/first-run"
# A bundled robot profile is found by its name beside the installed program:
# the mission runs (and fails, exit 1: the 2015-measured robot turns short),
# where a profile not found would be a usage error (exit 2).
status=0
"$unpacked/usr/bin/ronny" mission --maze "$unpacked/usr/share/ronny/mazes/01-straight.txt" --robot 2015-measured \
  --json >"$work/measured-mission.json" 2>&1 || status=$?
[ "$status" -eq 1 ] || { cat "$work/measured-mission.json"; fail "ronny mission --robot 2015-measured exited $status"; }
echo "robots: the installed ronny found the bundled 2015-measured profile"

desktop-file-validate "$unpacked/usr/share/applications/org.ronnyrobot.Station.desktop"
appstreamcli validate --no-net "$unpacked/usr/share/metainfo/org.ronnyrobot.Station.metainfo.xml"
echo "check_deb: $(wc -l <"$work/files.txt") entries, all checks passed"
