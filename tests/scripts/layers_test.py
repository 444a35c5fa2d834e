"""The layers hold: each violation planted in a copy of src/ is caught, by the build or by
scripts/check_layers.py, and those the build can catch fail to compile.

Each case plants one include in one unit of a fresh copy of the tree. The check must name
that unit and line. Where the include names a header the unit's target cannot reach (another
folder's private header, Cairo's folder outside the vector backend), the unit is also compiled
(syntax only) with its own command from the build's compile_commands.json, pointed at the
copy, and must fail. An include the compiler finds anyway (GL's, EGL's and JSON's headers on
its default path, a relative path into another folder) must be caught by the check. The
untouched copy must pass both.

Usage: /usr/bin/python3 tests/scripts/layers_test.py SOURCE_ROOT COMPILE_COMMANDS_JSON
"""

import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

# (unit under src/, the line planted, whether the build must fail too)
CASES = [
    ("pipeline/still.cpp", '#include "gl.hpp"', True),
    ("image/png.cpp", "#include <nlohmann/json.hpp>", False),
    ("core/orthogonal.cpp", "#include <cairo.h>", True),
    ("scene/markup.cpp", "#include <cairo.h>", True),
    ("render/layout/text.cpp", '#include "gl.hpp"', True),
    ("render/vector/vector_polygons.cpp", '#include "gl.hpp"', True),
    ("render/layout/framing.cpp", '#include "gl_state.hpp"', True),
    ("render/layout/plan.cpp", '#include  "gl.hpp"', True),
    ("render/layout/draw_list.cpp", "#include <GL/glcorearb.h>", False),
    # Beyond the nine: other spellings of the same breaches.
    ("render/layout/geometry.cpp", '#include "../gl/gl.hpp"', False),
    ("render/layout/label_layout.cpp", "#include <cairo/cairo.h>", False),
    ("pipeline/frames.cpp", "  #  include\t<EGL/egl.h>", False),
    ("render/gl/shader.cpp", '#include "vector_canvas.hpp"', True),
    ("render/vector/page_crop.cpp", '#include "../../scene/scene_reader.hpp"', False),
    ("pipeline/batch.cpp", '#include "draw_list.hpp"', True),
    ("core/euler.cpp", "#if __has_include(<assimp/scene.h>)\n#endif", False),
    ("render/layout/text.cpp", "#define HEADER <GL/glcorearb.h>\n#include HEADER", False),
    ("python/module.cpp", '#include "figure_flags.hpp"', True),
    ("python/module.cpp", "#include <CLI/CLI.hpp>", False),
    ("python/module.cpp", "#include <nlohmann/json.hpp>", False),
]


def compile_unit(commands, root, copy, unit):
    """Compiles the copy's unit with the build's command for the original; True if it builds."""
    original = os.path.join(root, "src", unit)
    entry = next((e for e in commands if os.path.normpath(e["file"]) == original), None)
    if entry is None:
        sys.exit(f"layers_test: {original} is not in compile_commands.json")
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    out = []
    skip = False
    for arg in args:
        if skip:
            skip = False
            continue
        if arg == "-o":
            skip = True
            continue
        out.append(arg.replace(os.path.join(root, "src") + "/", os.path.join(copy, "src") + "/"))
    out += ["-fsyntax-only", "-O0"]
    run = subprocess.run(out, cwd=entry["directory"], capture_output=True, text=True)
    return run.returncode == 0, run.stderr


def check(copy):
    run = subprocess.run(["/usr/bin/python3", os.path.join(copy, "scripts", "check_layers.py"),
                          copy], capture_output=True, text=True)
    return run.returncode, run.stdout + run.stderr


def main():
    root = os.path.abspath(sys.argv[1])
    with open(sys.argv[2], encoding="utf-8") as f:
        commands = json.load(f)
    failures = []
    with tempfile.TemporaryDirectory() as work:
        pristine = os.path.join(work, "pristine")
        shutil.copytree(os.path.join(root, "src"), os.path.join(pristine, "src"))
        os.makedirs(os.path.join(pristine, "scripts"))
        shutil.copy(os.path.join(root, "scripts", "check_layers.py"),
                    os.path.join(pristine, "scripts"))
        status, output = check(pristine)
        if status != 0:
            failures.append(f"the untouched tree fails the check:\n{output}")
        for unit, line, build_fails in CASES:
            copy = os.path.join(work, "copy")
            shutil.rmtree(copy, ignore_errors=True)
            shutil.copytree(pristine, copy)
            path = os.path.join(copy, "src", unit)
            with open(path, encoding="utf-8") as f:
                text = f.read()
            # After the unit's first line (its own header, or a comment): inside the file,
            # where a real include would go.
            first, rest = text.split("\n", 1)
            with open(path, "w", encoding="utf-8") as f:
                f.write(first + "\n" + line + "\n" + rest)
            status, output = check(copy)
            where = f"src/{unit}:"
            if status == 0 or where not in output:
                failures.append(f"{unit}: {line!r} is not caught by the check:\n{output}")
            builds, errors = compile_unit(commands, root, copy, unit)
            if build_fails and builds:
                failures.append(f"{unit}: {line!r} builds, though its target cannot reach it")
            print(f"{unit}: {line!r}: check {'caught' if status else 'MISSED'}, "
                  f"build {'passes' if builds else 'fails'}")
        builds, errors = compile_unit(commands, root, pristine, "render/layout/text.cpp")
        if not builds:
            failures.append(f"the untouched render/layout/text.cpp does not build:\n{errors}")
    for failure in failures:
        print("layers_test: " + failure, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
