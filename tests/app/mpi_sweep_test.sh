#!/bin/sh
# `mpirun -np 2 vibrogas sweep` gives the sweep.csv of the same sweep on threads, numbers and seeds
# alike (each rank runs every second run; rank 0 gathers and writes). Exit 77 (skipped) with the
# reason when this build has no MPI or mpirun is missing.
# Usage: mpi_sweep_test.sh VIBROGAS_BINARY VIBROGAS_MPI(ON/OFF)
set -eu
bin=$1
case "${2:-OFF}" in ON | on | 1 | TRUE | true) ;; *)
    echo "SKIPPED: built without MPI (VIBROGAS_MPI off: install libopenmpi-dev and reconfigure)"
    exit 77
    ;;
esac
if ! command -v mpirun >/dev/null 2>&1; then
    echo "SKIPPED: mpirun not found (install openmpi-bin)"
    exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/small.toml" <<'TOML'
seed = 7
[particles]
n = 100
[steady]
window_time = 200.0
tolerance = 0.1
max_time = 2000.0
[average]
time = 1000.0
blocks = 5
[observables]
bins = 8
[output]
progress = "none"
TOML
args="sweep $dir/small.toml --vary alpha=0.8,0.9 --vary eta0=0.03,0.04 --replicas 2"
# CI runs as root, which OpenMPI refuses unless told (STACK.md); 2 ranks fit 2 cores.
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 "$bin" $args --out "$dir/mpi"
"$bin" $args --jobs 2 --out "$dir/threads"
rows=$(wc -l <"$dir/mpi/sweep.csv")
[ "$rows" -eq 5 ] || { echo "FAIL: MPI sweep.csv has $rows lines, expected header + 4"; exit 1; }
if ! cmp "$dir/mpi/sweep.csv" "$dir/threads/sweep.csv"; then
    diff "$dir/mpi/sweep.csv" "$dir/threads/sweep.csv" | head -5
    echo "FAIL: the MPI sweep.csv differs from the threaded one"
    exit 1
fi
# The ranks wrote the runs themselves: every run's files match, replica by replica.
for f in "$dir"/threads/*/rep*/summary.json "$dir"/threads/*/merged/profiles.csv; do
    cmp "$f" "$dir/mpi/${f#"$dir/threads/"}" || { echo "FAIL: $f differs"; exit 1; }
done
echo "OK: mpirun -np 2 and 2 threads wrote the same sweep.csv and runs"
