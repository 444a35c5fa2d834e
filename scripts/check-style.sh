#!/usr/bin/env bash
# clang-format (the repo's .clang-format) and clang-tidy (.clang-tidy) over the project's
# sources; clang-tidy skips a unit whose result cannot have changed since a clean run. Needs a configured build tree for compile_commands.json (scripts/test.sh makes one).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if ! command -v clang-format >/dev/null || ! command -v clang-tidy >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  sudo=(); [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq && "${sudo[@]}" apt-get install -y -qq clang-format clang-tidy
fi
mapfile -t sources < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp')
echo "== clang-format: ${#sources[@]} files =="
clang-format --dry-run --Werror "${sources[@]}"
[ -f build/release/compile_commands.json ] || cmake --preset release >/dev/null
# stb_backend.cpp is stb's own implementation compiled in one translation unit: not ours to lint.
mapfile -t units < <(git ls-files --cached --others --exclude-standard 'src/*.cpp' |
                     grep -v '^src/image/stb_backend.cpp$')
echo "== clang-tidy: ${#units[@]} translation units =="
# In parallel, and only the units whose result can have changed since a clean run (keyed by the
# preprocessed unit: scripts/clang-tidy-cached.py).
if ! python3 scripts/clang-tidy-cached.py build/release "${units[@]}"; then
  echo "clang-tidy found problems" >&2
  exit 1
fi
echo "style checks passed"
