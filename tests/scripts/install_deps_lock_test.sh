#!/usr/bin/env bash
# scripts/install-deps.sh says it is waiting when another process holds the package manager's lock
# (dpkg takes fcntl locks; a second apt failed at once with "Unable to acquire the dpkg frontend
# lock" before apt-get got -o DPkg::Lock::Timeout). A stand-in lock file is held by a child here.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
lock=$(mktemp -d)/lock-frontend
python3 -c '
import fcntl, sys, time
f = open(sys.argv[1], "w"); fcntl.lockf(f, fcntl.LOCK_EX); print("held", flush=True); time.sleep(30)
' "$lock" > "$lock.ready" &
holder=$!
trap 'kill $holder 2>/dev/null || true; rm -rf "$(dirname "$lock")"' EXIT
for _ in $(seq 100); do grep -q held "$lock.ready" 2>/dev/null && break; sleep 0.1; done
out=$(INSTALL_DEPS_LOCK_PATHS="^$lock\$" "$here/scripts/install-deps.sh" --say-if-locked)
echo "$out"
grep -q "waiting .* lock held by pid $holder" <<<"$out"
kill $holder; wait $holder 2>/dev/null || true
out=$(INSTALL_DEPS_LOCK_PATHS="^$lock\$" "$here/scripts/install-deps.sh" --say-if-locked)
[ -z "$out" ] || { echo "said waiting with no lock held: $out"; exit 1; }
grep -q 'DPkg::Lock::Timeout=600' "$here/scripts/install-deps.sh"
echo ok
