#!/usr/bin/env bash
# Installs the system packages a build needs, only those missing (idempotent,
# non-interactive, through sudo when not root). Usage: install-deps.sh run|test
set -euo pipefail
cd "$(dirname "$0")"
want="${1:-test}"

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }
available() { [ -n "$(apt-cache policy "$1" 2>/dev/null | sed -n 's/^ *Candidate: //p' | grep -v '(none)')" ]; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

updated=no
update_once() {
  if [ "$updated" = no ]; then
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q >/dev/null
    updated=yes
  fi
}

missing=()
while read -r group alternatives; do
  case "$group" in ''|'#'*) continue ;; esac
  if [ "$group" = test ] && [ "$want" != test ]; then continue; fi
  if [ "$group" = optional ] && [ "$want" != test ]; then continue; fi
  IFS='|' read -r -a names <<<"$alternatives"
  have=no
  for name in "${names[@]}"; do installed "$name" && have=yes && break; done
  [ "$have" = yes ] && continue
  update_once
  chosen=""
  for name in "${names[@]}"; do available "$name" && chosen="$name" && break; done
  if [ -n "$chosen" ]; then
    missing+=("$chosen")
  elif [ "$group" != optional ]; then
    echo "install-deps: no package offers ${alternatives} on this system" >&2
    exit 1
  fi
done < packages.txt

if [ "${#missing[@]}" -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
    "${missing[@]}"
else
  echo "install-deps: all ${want} packages are installed"
fi
