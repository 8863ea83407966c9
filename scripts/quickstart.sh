#!/usr/bin/env bash
# The README's first command: installs missing Debian packages, builds vibrogas (Release) and runs
# the default job: the paper's vibrated monodisperse gas (assets/presets/default.toml), measured
# (profiles, distributions, summary) and rendered (a 10-second movie and the last frame).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
"$root/scripts/install-deps.sh"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target vibrogas
out="$root/out/default"
"$root/build/app/vibrogas" run assets/presets/default.toml --out "$out"
"$root/build/app/vibrogas" render assets/presets/default.toml --out "$out" --movie "$out/movie.mp4" --duration 10 --start 2000
echo
echo "default job done: measurements in $out (run.json, profiles.csv, distributions/, summary.json),"
echo "                  movie $out/movie.mp4 and last frame $out/final.png"
