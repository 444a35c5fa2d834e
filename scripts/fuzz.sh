#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang, ASan + UBSan) and runs them over the seed
# corpora in tests/fuzz/corpus/. Usage:
#   scripts/fuzz.sh ci                 each target for a short, fixed number of runs (CI: 20000,
#                                      400 for mesh), and the assimp crashes replayed
#   scripts/fuzz.sh long [TARGET...]   10 million runs or 30 minutes per target, new inputs
#                                      kept in build/fuzz/work/<target>/
# A crash leaves its reproducer as build/fuzz/crash-* (or ./crash-*); add it to the corpus and
# a regression test with the fix.
#
# The mesh target runs assimp in-process for coverage; rotviz runs it in a child process. A
# crash inside assimp cannot be fixed here, only contained: `long mesh` keeps fuzzing past
# crashes (libFuzzer's -fork=1 -ignore_crashes=1), leaves them in build/fuzz/mesh-crashes/ and
# replays each through the child process, where it must end as an error. Such reproducers go to
# tests/fuzz/assimp-crashes/ (not the corpus, which must not crash in-process), which the test
# MeshFuzzRegressions.AssimpCrashesAreContained and `ci` replay.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mode="${1:-ci}"
shift || true
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  sudo=(); [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq && "${sudo[@]}" apt-get install -y -qq clang libclang-rt-14-dev
fi
cmake --preset fuzz >/dev/null
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(rotation_spec scene png mesh mesh_reply)
cmake --build build/fuzz --target "${targets[@]/%/_fuzz}" >/dev/null
# intercept_tls_get_addr=0: see tests/sanitizers/lsan.supp.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:intercept_tls_get_addr=0"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan-fuzz.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
for target in "${targets[@]}"; do
  exe="build/fuzz/fuzz/${target}_fuzz"
  seeds="tests/fuzz/corpus/$target"
  if [ "$mode" = ci ] && [ "$target" = mesh ]; then
    # Fewer runs (assimp imports run at ~30 per second under ASan). A crash inside assimp is
    # expected in-process (any change to the instrumented code moves the mutations onto another
    # one: a PLY that aborts in assimp's post-processing was found that way); CI keeps going past
    # it and requires each one found to end as an error through the child process, as in `long`.
    scratch="$(mktemp -d)"
    crashes="$(mktemp -d)"
    cp -r "$seeds"/. "$scratch"/
    "$exe" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -runs=400 -seed=1 \
           -max_len=65536 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$crashes/" \
           "$scratch" 2>&1 | grep -E '^#[0-9]+:' | tail -1
    found=("$crashes"/*)
    if [ -e "${found[0]}" ]; then
      echo "mesh: ${#found[@]} crash(es) inside assimp in-process, replayed through the child:"
      ROTVIZ_FUZZ_MESH_ISOLATED=1 "$exe" "${found[@]}" 2>&1 | grep -c '^Executed' |
        sed 's/$/ replayed: contained/'
    fi
    rm -rf "$scratch" "$crashes"
    # The known ones, through the child process (from a file and from memory).
    for memory in "" 1; do
      ROTVIZ_FUZZ_MESH_ISOLATED=1 ROTVIZ_FUZZ_MESH_MEMORY="$memory" "$exe" \
        tests/fuzz/assimp-crashes/* 2>&1 | grep -c '^Executed' |
        sed 's/$/ assimp crash(es) replayed through the child process: contained/'
    done
  elif [ "$mode" = ci ]; then
    # The seeds, then a fixed number of mutations of them, without writing anything back.
    scratch="$(mktemp -d)"
    cp -r "$seeds"/. "$scratch"/
    "$exe" -runs=20000 -seed=1 -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
           -artifact_prefix=build/fuzz/ "$scratch" 2>&1 | tail -1
    rm -rf "$scratch"
  elif [ "$target" = mesh ]; then
    work="build/fuzz/work/$target"
    crashes="build/fuzz/mesh-crashes"
    mkdir -p "$work" "$crashes"
    "$exe" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -runs=10000000 \
           -max_total_time=1800 -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
           -artifact_prefix="$crashes/" "$work" "$seeds" 2>&1 | grep -E '^#[0-9]+:' | tail -3
    found=("$crashes"/*)
    if [ -e "${found[0]}" ]; then
      echo "mesh: ${#found[@]} crash(es) in-process, replayed through the child process:"
      ROTVIZ_FUZZ_MESH_ISOLATED=1 "$exe" "${found[@]}" 2>&1 | grep -c '^Executed' |
        sed 's/$/ replayed: contained/'
    fi
  else
    work="build/fuzz/work/$target"
    mkdir -p "$work"
    "$exe" -runs=10000000 -max_total_time=1800 -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
           -print_final_stats=1 -artifact_prefix=build/fuzz/ "$work" "$seeds" 2>&1 | tail -15
  fi
done
