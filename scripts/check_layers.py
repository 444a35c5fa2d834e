"""The layers of docs/architecture.md, checked on every include of src/ against an allow-list.

Each folder of src/ may include the standard library, the system and library headers its
layer names, and the project headers of the layers below it; anything else is a violation:
a header of a layer above, another library's private header (reached by a relative path or
otherwise), a library header the layer must not see (GL, EGL, Cairo, FreeType, assimp, JSON,
CLI11, stb), an include whose target is a macro the layer is not allowed, or a name the
folder cannot reach at all. Every form is read: `#include`, `# include`, tabs, any number of
spaces, `__has_include`. Prints each violation as FILE:LINE: INCLUDE <- WHY and exits 1 if
there is one.

Usage: /usr/bin/python3 scripts/check_layers.py [SOURCE_ROOT]   (default: this repository)
"""

import os
import re
import sys

# The C++ standard library's headers (C++20), the C library's as C++ names them.
STD = set("""
algorithm any array atomic barrier bit bitset charconv chrono codecvt compare complex concepts
condition_variable coroutine deque exception execution expected filesystem format
forward_list fstream functional future initializer_list iomanip ios iosfwd iostream istream
iterator latch limits list locale map memory memory_resource mutex new numbers numeric
optional ostream queue random ranges ratio regex scoped_allocator semaphore set
shared_mutex source_location span sstream stack stdexcept stop_token streambuf string
string_view syncstream system_error thread tuple type_traits typeindex typeinfo
unordered_map unordered_set utility valarray variant vector version
cassert cctype cerrno cfenv cfloat cinttypes climits clocale cmath csetjmp csignal cstdarg
cstddef cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype
""".split())
# POSIX and Linux system interfaces.
POSIX = re.compile(r"^(unistd|fcntl|dlfcn|poll|spawn|pthread|signal|errno|sys/[a-z_]+)\.h$")

# What each system or library header is, by name.
GROUPS = [
    ("std", lambda name: name in STD),
    ("posix", lambda name: bool(POSIX.match(name))),
    ("simd", lambda name: bool(re.match(r"^[a-z]mmintrin\.h$", name))),
    ("eigen", lambda name: name.startswith("Eigen/")),
    ("gl", lambda name: name.startswith(("GL/", "EGL/", "KHR/"))),
    ("cairo", lambda name: bool(re.match(r"^(cairo/)?cairo(-[a-z]+)?\.h$", name))),
    ("freetype", lambda name: name == "ft2build.h" or name.startswith(("freetype/", "freetype2/"))),
    ("assimp", lambda name: name.startswith("assimp/")),
    ("json", lambda name: name.startswith("nlohmann/")),
    ("stb", lambda name: name.startswith("stb/") or name.startswith("stb_")),
    ("cli11", lambda name: name.startswith("CLI/")),
    ("pybind11", lambda name: name.startswith("pybind11/")),
    ("deflate", lambda name: name in ("libdeflate.h", "zlib.h")),
    ("tinygltf", lambda name: name == "tiny_gltf.h"),
]

# The layers: their folders under src/ (the first that holds a file is its layer), their
# public include folders, their private folders, and generated headers.
LAYERS = {
    "base": {"dir": "base", "public": ["base/include"]},
    "core": {"dir": "core", "public": ["core/include"], "generated": ["rotviz/core/version.hpp"]},
    "image": {"dir": "image", "public": ["image/include"]},
    "scene": {"dir": "scene", "public": ["scene/include"],
              "generated": ["rotviz_scene_embedded.hpp"]},
    "layout": {"dir": "render/layout", "public": ["render/layout/include"],
               "generated": ["rotviz_render_layout_embedded.hpp"]},
    "gl": {"dir": "render/gl", "public": ["render/gl/include"],
           "generated": ["rotviz_render_gl_embedded.hpp"]},
    "vector": {"dir": "render/vector", "public": ["render/vector/include"]},
    "web": {"dir": "render/web", "public": ["render/web/include"],
            "generated": ["rotviz_render_web_embedded.hpp"]},
    "pipeline": {"dir": "pipeline", "public": ["pipeline/include"]},
    "cli": {"dir": "cli", "public": []},
    "python": {"dir": "python", "public": []},
}

# What each layer may include: system groups, and of the project's layers, whose public
# headers ("layer") and whose private ones ("layer/private"). A layer's own private headers
# are always allowed.
ALLOWED = {
    "base": ({"std"}, {"base"}),
    "core": ({"std", "eigen"}, {"base", "core"}),
    "image": ({"std", "posix", "simd", "stb", "deflate"}, {"base", "image"}),
    "scene": ({"std", "posix", "eigen", "assimp", "json"}, {"base", "core", "scene"}),
    "layout": ({"std", "eigen", "stb"}, {"base", "core", "image", "scene", "layout"}),
    "gl": ({"std", "posix", "eigen", "gl"},
           {"base", "core", "image", "scene", "layout", "layout/private", "gl"}),
    "vector": ({"std", "eigen", "cairo", "freetype"},
               {"base", "core", "image", "scene", "layout", "layout/private", "vector"}),
    "web": ({"std", "eigen", "tinygltf"},
            {"base", "core", "image", "scene", "layout", "layout/private", "web"}),
    "pipeline": ({"std", "posix", "eigen", "json"},
                 {"base", "core", "image", "scene", "layout", "gl", "vector", "web", "pipeline"}),
    "cli": ({"std", "posix", "eigen", "cli11", "json"},
            {"base", "core", "image", "scene", "layout", "gl", "vector", "web", "pipeline", "cli"}),
    "python": ({"std", "pybind11"},
               {"base", "core", "image", "scene", "layout", "gl", "vector", "web", "pipeline"}),
}
# Includes whose target is a macro: FreeType's own way (after ft2build.h).
MACROS = {"vector": re.compile(r"^FT_[A-Z_]+_H$")}
# The private folders a layer's units reach through their include path (besides their own).
REACHES = {"gl": ["render/layout"], "vector": ["render/layout"], "web": ["render/layout"]}

WHY = {
    "base": "base is the standard library only: Result and Error, for every layer",
    "core": "core includes only Eigen, base and the standard library",
    "image": "image depends on nothing of the project but base (PNG through stb and libdeflate)",
    "scene": "scene includes core only (assimp and JSON inside), no rendering",
    "layout": "render/layout links neither GL nor Cairo: core, image, scene and its own",
    "gl": "render/gl is the GL backend: the layout, GL and EGL, no Cairo",
    "vector": "render/vector is the vector backend: the layout, Cairo and FreeType, no GL",
    "web": "render/web is the web backend: the layout and tinygltf, no GL, no Cairo",
    "pipeline": "pipeline sees the libraries' public headers only: no GL, no Cairo, no CLI",
    "cli": "cli sees the libraries' public headers only",
    "python": "the Python module sees pybind11 and the libraries' public headers only, no CLI",
}

INCLUDE = re.compile(r"^\s*#\s*include(?![A-Za-z_])\s*(.*?)\s*(//.*|/\*.*)?$")
HAS_INCLUDE = re.compile(r"__has_include\s*\(\s*([<\"][^>\"]*[>\"])\s*\)")


def layer_of(src, path):
    rel = os.path.relpath(path, src)
    best = None
    for name, layer in LAYERS.items():
        folder = layer["dir"]
        if rel == folder or rel.startswith(folder + "/"):
            if best is None or len(folder) > len(LAYERS[best]["dir"]):
                best = name
    return best


def is_public(src, path):
    for layer in LAYERS.values():
        for folder in layer["public"]:
            if os.path.abspath(path).startswith(os.path.join(src, folder) + "/"):
                return True
    return False


def resolve(src, unit, name, quoted):
    """The project file an include names, as the unit's include path reaches it, or None."""
    layer = layer_of(src, unit)
    candidates = []
    if quoted:
        candidates.append(os.path.join(os.path.dirname(unit), name))
    own = LAYERS[layer]
    candidates += [os.path.join(src, own["dir"], name)] if not quoted else []
    candidates += [os.path.join(src, folder, name) for folder in REACHES.get(layer, [])]
    # Public headers of every library, as the targets that link them see them.
    for other in LAYERS.values():
        candidates += [os.path.join(src, folder, name) for folder in other["public"]]
    for candidate in candidates:
        if os.path.isfile(candidate):
            return os.path.normpath(candidate), None
    for other_name, other in LAYERS.items():
        if name in other.get("generated", []):
            return None, other_name
    return None, None


def check_include(src, unit, layer, target):
    """Why the include breaks the layer's rule, or None."""
    groups, projects = ALLOWED[layer]
    if not target or target[0] not in "<\"":
        macro = MACROS.get(layer)
        if macro and macro.match(target):
            return None
        return "an include of a macro or of nothing the checker can read"
    closing = ">" if target[0] == "<" else "\""
    if len(target) < 2 or target[-1] != closing:
        return "an include the checker cannot read"
    name = target[1:-1]
    quoted = target[0] == "\""
    path, generated = resolve(src, unit, name, quoted)
    if generated is not None:
        # A generated rotviz/... header is public (the version); an embedded resource's
        # header is its library's own.
        if generated == layer or (name.startswith("rotviz/") and generated in projects):
            return None
        return f"a generated header of {generated}"
    if path is not None:
        owner = layer_of(src, path)
        if owner is None:
            return "a file outside the libraries' folders"
        if owner == layer:
            return None
        kind = owner if is_public(src, path) else owner + "/private"
        if kind in projects:
            return None
        return (f"{owner}'s private header" if kind.endswith("/private") else
                f"a header of {owner}")
    # Not the project's: a system header is judged by its name, with quotes or without.
    for group, test in GROUPS:
        if test(name):
            return None if group in groups else f"{group} is not for this layer"
    if name.startswith("rotviz") or quoted:
        return "a header this folder cannot reach"
    return "a header on no layer's allow-list"


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), ".."))
    src = os.path.join(root, "src")
    violations = []
    for folder, _, files in sorted(os.walk(src)):
        for file in sorted(files):
            if not re.search(r"\.(c|cc|cpp|cxx|h|hh|hpp|hxx|inl|ipp)$", file):
                continue
            unit = os.path.join(folder, file)
            layer = layer_of(src, unit)
            rel = os.path.relpath(unit, root)
            if layer is None:
                violations.append(f"{rel}: a source file in no layer's folder")
                continue
            with open(unit, encoding="utf-8", errors="replace") as text:
                for number, line in enumerate(text, 1):
                    targets = []
                    match = INCLUDE.match(line)
                    if match:
                        targets.append(match.group(1))
                    targets += HAS_INCLUDE.findall(line)
                    for target in targets:
                        why = check_include(src, unit, layer, target)
                        if why:
                            violations.append(
                                f"{rel}:{number}: {line.strip()}   <- {why} ({WHY[layer]})")
    for violation in violations:
        print(violation)
    if violations:
        print(f"check-layers: {len(violations)} include(s) break the layers", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
