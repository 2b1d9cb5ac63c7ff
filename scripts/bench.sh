#!/usr/bin/env bash
# Runs every benchmark the host build produced, one after another (two cores
# are shared: never run benchmarks in parallel with a build).
set -euo pipefail
cd "$(dirname "$0")/.."
shopt -s nullglob
benches=(build/host/bench/*)
if [[ ${#benches[@]} -eq 0 ]]; then
  echo "bench: no benchmarks built yet"
  exit 0
fi
for b in "${benches[@]}"; do
  echo "=== $b"
  "$b"
done
