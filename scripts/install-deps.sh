#!/usr/bin/env bash
# Installs the Debian packages listed in deps/debian-packages.txt that are not installed yet.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
only_say=0
[ "${1:-}" = "--say-if-locked" ] && only_say=1  # tests: report a held lock and stop
# Another package manager (unattended-upgrades on a fresh machine, a second apt) may hold the dpkg
# or apt-lists lock: wait for it, up to 10 minutes, and say so, instead of failing at once.
lock_wait=(-o DPkg::Lock::Timeout=600)
lock_paths=${INSTALL_DEPS_LOCK_PATHS:-^/var/(lib/dpkg/lock|lib/apt/lists/lock|cache/apt/archives/lock)}
say_if_locked() {
  local holder
  holder=$(lslocks -n -o PID,PATH 2>/dev/null |
    awk -v re="$lock_paths" '$2 ~ re {print $1; exit}') || true
  if [ -n "$holder" ]; then
    echo "install-deps: waiting (up to 10 min) for the package manager lock held by pid $holder" \
      "($(ps -o comm= -p "$holder" 2>/dev/null || echo gone))"
  fi
}
if [ "$only_say" -eq 1 ]; then say_if_locked; exit 0; fi

mapfile -t wanted < <(grep -v '^\s*#' "$here/deps/debian-packages.txt" | grep -v '^\s*$')
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#wanted[@]} Debian packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
say_if_locked
"${sudo_cmd[@]}" apt-get "${lock_wait[@]}" update -qq
say_if_locked
"${sudo_cmd[@]}" apt-get "${lock_wait[@]}" install -y -q --no-install-recommends "${missing[@]}"
