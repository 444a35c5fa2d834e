#!/usr/bin/env bash
# README's second command: install what is missing, then build and run the whole test suite,
# once in release and once under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/setup.sh
for preset in release asan; do
  echo "== rotviz tests: $preset =="
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  # The suite runs in parallel, a test per core: tests share no files or folders (each CLI
  # test works in a folder of its own), so none needs a lock.
  ctest --preset "$preset" --parallel "$(nproc)"
done
