#!/usr/bin/env bash
# README's second command: install what is missing, then build and run the whole test suite,
# once in release and once under AddressSanitizer + UndefinedBehaviorSanitizer. Each phase
# prints its wall time ("== phase NAME: N s").
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
start=$SECONDS
scripts/setup.sh
echo "== phase setup: $((SECONDS - start)) s"
for preset in release asan; do
  echo "== rotviz tests: $preset =="
  start=$SECONDS
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  echo "== phase build-$preset: $((SECONDS - start)) s"
  # The suite runs in parallel, a test per core: tests share no files or folders (each CLI
  # test works in a folder of its own), so none needs a lock.
  start=$SECONDS
  ctest --preset "$preset" --parallel "$(nproc)"
  echo "== phase ctest-$preset: $((SECONDS - start)) s"
done
