#!/usr/bin/env python3
"""clang-tidy over translation units, in parallel, skipping those whose result cannot have
changed since a clean run.

Usage: clang-tidy-cached.py BUILD_DIR UNIT...

A unit is clean when clang-tidy found nothing in it. Its key hashes what decides clang-tidy's
result: the clang-tidy version, the .clang-tidy file, the unit's path in the tree and the unit
preprocessed by its own compile command (every header it includes, as included; no line
markers, so the folder a clone lies in does not matter). A clean unit's key is kept under
${XDG_CACHE_HOME:-~/.cache}/rotviz-clang-tidy; a unit whose key is there is not linted again.
Exit status 1, with clang-tidy's findings, when any unit has findings.
"""

import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys


# clang-tidy's count of the warnings it saw and did not show (system headers, filtered ones).
GENERATED = re.compile(r"^[0-9]+ warnings?( and [0-9]+ errors?)? generated\.?$")


def preprocessed(entry):
    """The unit as its compile command preprocesses it, or None where that fails."""
    if "arguments" in entry:
        args = list(entry["arguments"])
    else:
        args = shlex.split(entry["command"])
    out = []
    skip = False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-c", "-MD", "-MMD") or a.startswith("-o"):
            continue
        out.append(a)
    result = subprocess.run(out + ["-E", "-P"], cwd=entry["directory"], capture_output=True)
    return result.stdout if result.returncode == 0 else None


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    build = sys.argv[1]
    units = sys.argv[2:]
    root = os.getcwd()
    with open(os.path.join(build, "compile_commands.json")) as f:
        commands = {os.path.realpath(os.path.join(e["directory"], e["file"])): e for e in json.load(f)}
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True).stdout
    with open(os.path.join(root, ".clang-tidy"), "rb") as f:
        config = f.read()
    cache = os.path.join(os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache")),
                         "rotviz-clang-tidy")
    os.makedirs(cache, exist_ok=True)

    def key(unit):
        entry = commands.get(os.path.realpath(unit))
        text = preprocessed(entry) if entry else None
        if text is None:
            return None
        h = hashlib.sha256()
        for part in (version, config, unit.encode(), text):
            h.update(hashlib.sha256(part).digest())
        return h.hexdigest()

    def lint(unit):
        k = key(unit)
        if k is not None and os.path.exists(os.path.join(cache, k)):
            return unit, True, "", True
        result = subprocess.run(["clang-tidy", "-p", build, "--quiet", unit], capture_output=True,
                                text=True)
        findings = "\n".join(
            line for line in (result.stdout + result.stderr).splitlines()
            if not GENERATED.match(line))
        clean = result.returncode == 0 and "warning:" not in findings and "error:" not in findings
        if clean and k is not None:
            with open(os.path.join(cache, k), "w") as f:
                f.write(unit + "\n")
        return unit, clean, findings, False

    jobs = os.cpu_count() or 1
    failed = 0
    cached = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for unit, clean, findings, hit in pool.map(lint, units):
            cached += 1 if hit else 0
            if not clean:
                failed += 1
                print(findings.strip() or f"{unit}: clang-tidy failed", flush=True)
    print(f"clang-tidy: {len(units)} units, {cached} unchanged since a clean run, "
          f"{len(units) - cached} linted")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
