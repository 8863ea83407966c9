#!/usr/bin/env bash
# The README's first command: installs missing Debian packages, builds vibrogas (Release) and runs
# the default job (the paper's vibrated monodisperse gas, assets/presets/default.toml).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
"$root/scripts/install-deps.sh"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target vibrogas
exec "$root/build/app/vibrogas" run assets/presets/default.toml --out out/default "$@"
