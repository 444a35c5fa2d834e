#!/usr/bin/env bash
# Installs the built rotviz into a scratch prefix, then configures, builds and tests the
# example project examples/image-test against it through find_package(rotviz), as a user
# would. Usage: example_test.sh BUILD_DIR SOURCE_DIR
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
