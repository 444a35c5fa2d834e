#!/usr/bin/env bash
# scripts/check-deps.sh on two small ninja trees built here: one whose dependency records hold
# a path into the source tree relative to the build folder (as the compiler cache writes them),
# which is the project's own and must pass; and one that also includes a header no Debian
# package owns, which must fail naming that header and nothing else.
#
# Usage: check_deps_test.sh SOURCE_DIR   (the trees go to a temporary folder: outside the
# source tree, where a stray header is not the project's own)
set -euo pipefail
source_dir="$(cd "$1" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/foreign"

# A build folder with one unit that includes a project header through a relative -I, and
# optionally one from a folder outside every package, linked into a program.
tree() {
  local build="$1" extra="$2"
  mkdir -p "$build"
  local include base
  include="$(realpath --relative-to="$build" "$source_dir/src/image/include")"
  base="$(realpath --relative-to="$build" "$source_dir/src/base/include")"
  printf '#include "rotviz/image/image.hpp"\n%s\nint main() { return 0; }\n' "$extra" \
    >"$build/unit.cpp"
  cat >"$build/build.ninja" <<NINJA
rule cxx
  command = c++ -std=c++20 -I$include -I$base -I$work/foreign -MD -MF \$out.d -c \$in -o \$out
  depfile = \$out.d
  deps = gcc
rule link
  command = c++ \$in -o \$out -lm
build unit.o: cxx unit.cpp
build unit: link unit.o
NINJA
  ninja -C "$build" >/dev/null
}

echo 'inline int foreign = 1;' >"$work/foreign/foreign_only_here.hpp"
tree "$work/own" ""
tree "$work/stray" '#include "foreign_only_here.hpp"'

fail() { echo "check_deps_test: $*" >&2; exit 1; }

if ! out="$("$source_dir/scripts/check-deps.sh" "$work/own" 2>&1)"; then
  fail "a tree using only the project's own headers and the C++ library failed: $out"
fi
if out="$("$source_dir/scripts/check-deps.sh" "$work/stray" 2>&1)"; then
  fail "a tree including $work/foreign/foreign_only_here.hpp passed: $out"
fi
grep -q "foreign_only_here.hpp: used by the build, but no Debian package owns it" <<<"$out" ||
  fail "the failure does not name the stray header: $out"
if grep -q "image.hpp" <<<"$out"; then
  fail "the project's own header was taken for a system file: $out"
fi
echo "check_deps_test: passed"
