#!/usr/bin/env bash
# Usage: check_deb.sh BUILD_DIR WORK_DIR VERSION
set -euo pipefail
build="$1"; work="$2"; version="$3"
rm -rf "$work"; mkdir -p "$work/unpacked"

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

dpkg-deb -x "$deb" "$work/unpacked"
out=$("$work/unpacked/usr/bin/ronny" --version)
[ "$out" = "ronny $version" ] || fail "ronny --version said: $out"
out=$(QT_QPA_PLATFORM=offscreen "$work/unpacked/usr/bin/ronny-station" --version)
echo "$out" | grep -q "$version" || fail "ronny-station --version said: $out"

desktop-file-validate "$work/unpacked/usr/share/applications/org.ronnyrobot.Station.desktop"
appstreamcli validate --no-net "$work/unpacked/usr/share/metainfo/org.ronnyrobot.Station.metainfo.xml"
echo "check_deb: $(wc -l <"$work/files.txt") entries, all checks passed"
