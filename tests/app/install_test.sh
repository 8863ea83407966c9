#!/bin/sh
# `cmake --install build --prefix P` gives a P/bin/vibrogas that runs a preset by name from an
# empty folder outside the source tree, lists the installed presets, and finds nothing else it needs.
# Usage: install_test.sh CMAKE_COMMAND BUILD_DIR
set -eu
cmake=$1
build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$cmake" --install "$build" --prefix "$dir/prefix" >"$dir/install.log"
mkdir "$dir/empty"
cd "$dir/empty"
"$dir/prefix/bin/vibrogas" presets >"$dir/presets.txt" 2>"$dir/presets.err"
grep -q "^default " "$dir/presets.txt" || { echo "FAIL: presets lists no default"; cat "$dir/presets.txt"; exit 1; }
grep -q "$dir/prefix/share/vibrogas/presets" "$dir/presets.err" ||
    { echo "FAIL: presets not read from the prefix"; cat "$dir/presets.err"; exit 1; }
# The source tree must not be what it finds: hide it from the search (the build's fallback).
VIBROGAS_PRESETS= "$dir/prefix/bin/vibrogas" run default --n 100 --average-time 200 --set steady.max_time=400 \
    --set output.progress=none --out X >"$dir/run.log"
for f in run.json profiles.csv summary.json distributions/cx.csv; do
    [ -s "X/$f" ] || { echo "FAIL: X/$f missing"; cat "$dir/run.log"; exit 1; }
done
grep -q "\"run_file\": \"$dir/prefix/share/vibrogas/presets/default.toml\"" X/run.json ||
    { echo "FAIL: run.json does not name the installed preset"; grep run_file X/run.json; exit 1; }
echo "OK: installed vibrogas ran the default preset from $dir/empty"
