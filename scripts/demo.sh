#!/usr/bin/env bash
# README's first command: install what is missing, build (release), run the main job.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
echo
build/release/src/cli/rotviz solve "$@"
