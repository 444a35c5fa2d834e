#!/usr/bin/env bash
# README's first command: install what is missing, build the program (release, without the
# tests), and render the default figure to rotviz.png in the current folder (extra arguments go
# to `rotviz render`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
(
  cd "$root"
  scripts/setup.sh
  cmake --preset release >/dev/null
  # Only the program and what it links: the tests and benchmarks are README's second command's.
  cmake --build --preset release --target rotviz
)
"$root/build/release/src/cli/rotviz" render "$@"
if [ "$#" -eq 0 ]; then
  echo "rotviz: wrote ${PWD}/rotviz.png, the v_i -> v_f figure (\`rotviz solve\` prints its numbers)"
fi
