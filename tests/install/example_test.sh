#!/usr/bin/env bash
# Installs the built rotviz into a scratch prefix, then configures, builds and tests the
# example project examples/image-test against it through find_package(rotviz), as a user
# would; then tests/install/figures_only, a project declared with LANGUAGES NONE.
# Usage: example_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
source="$2"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$source/examples/image-test" -B "$scratch/example" -G Ninja \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/example" >/dev/null
ctest --test-dir "$scratch/example" --output-on-failure
# And a project with no compiler at all, which only renders and compares figures.
cmake -S "$source/tests/install/figures_only" -B "$scratch/figures" -G Ninja \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DROTVIZ_EXAMPLE_GOLDEN="$source/examples/image-test/golden/quarter_turn.png" >/dev/null
cmake --build "$scratch/figures" >/dev/null
ctest --test-dir "$scratch/figures" --output-on-failure
