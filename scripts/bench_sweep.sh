#!/bin/sh
# Sweep speed-up: a sweep on K worker threads should finish within 1.1x of (total run time / K).
# Runs the same sweep (P points of the default gas, one run each) on 1 and on K workers and prints
# the sum of the runs' own wall times (run.json wall_seconds, from the 1-worker sweep), the K-worker
# sweep's wall time and their ratio to the ideal total / K; then the same ratio against the run times
# measured inside the K-worker sweep (on a machine shared with other work, the runs slow down when
# K of them share the cores; this second ratio is the sweep's own overhead and load balance).
# Usage: scripts/bench_sweep.sh [BINARY] [K] [POINTS]   (defaults: build/app/vibrogas 2 8)
# AVG=T sets the runs' averaging time (default 4000, 0.2 s a run; the sweep's fixed cost of ~0.2 s
# then weighs 9%: AVG=40000 gives 2 s runs).
set -eu
bin=${1:-build/app/vibrogas}
k=${2:-2}
points=${3:-8}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
values=$(seq -s, 1 "$points" | sed 's/\([0-9]*\)/0.8\1/g')  # alpha = 0.81, 0.82, ...
args="sweep default --vary alpha=$values --n 300 --average-time ${AVG:-4000} --set output.progress=none"
now() { date +%s.%N; }
t0=$(now); "$bin" $args --jobs 1 --out "$dir/one" >/dev/null; t1=$(now)
"$bin" $args --jobs "$k" --out "$dir/many" >/dev/null; t2=$(now)
sum_walls() { cat "$1"/*/rep0/run.json | sed -n 's/.*"wall_seconds": \([0-9.e+-]*\).*/\1/p' | awk '{ s += $1 } END { print s }'; }
total=$(sum_walls "$dir/one")
inside=$(sum_walls "$dir/many")
awk -v p="$points" -v k="$k" -v total="$total" -v inside="$inside" -v t0="$t0" -v t1="$t1" -v t2="$t2" 'BEGIN {
    printf "runs: %d; sum of run times (1 worker): %.2f s; 1-worker sweep: %.2f s\n", p, total, t1 - t0
    printf "%d-worker sweep: %.2f s; ideal total/%d: %.2f s; ratio: %.3f\n", k, t2 - t1, k, total / k, (t2 - t1) / (total / k)
    printf "sum of run times inside the %d-worker sweep: %.2f s; sweep time / (that / %d): %.3f\n", k, inside, k, (t2 - t1) / (inside / k)
}'
