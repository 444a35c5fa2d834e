#!/usr/bin/env bash
# Installs the Debian packages rotviz builds and tests on, if any is missing. Runs apt-get as root,
# or through sudo when not root.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libcli11-dev nlohmann-json3-dev
  libgl-dev libegl-dev libassimp-dev libstb-dev libdeflate-dev zlib1g-dev
  libcairo2-dev libfreetype-dev
  # The web page (-o fig.html) bundles Debian's three.js, KaTeX and KaTeX's fonts; glTF files
  # (-o fig.glb) are written through tinygltf.
  libjs-three libjs-katex fonts-katex libtinygltf-dev
  libgtest-dev libbenchmark-dev
  python3-jsonschema valgrind
  # The Python package (src/python): pybind11 and the interpreter's headers to build it, numpy
  # for its arrays, pytest for its tests and its image-test plugin.
  pybind11-dev python3-dev python3-numpy python3-pytest
  # examples/notebook.ipynb, run headless by the tests (jupyter nbconvert --execute).
  python3-nbconvert python3-ipykernel
  # The Debian packages (scripts/package.sh): dpkg-shlibdeps and lintian.
  dpkg-dev lintian
  # A compiler cache across builds and fresh clones (CMakeLists.txt uses it where present), and
  # the style checks' tools (scripts/check-style.sh).
  ccache clang-format clang-tidy
  # The tests rasterise the PDF and SVG figures to compare them with the PNGs, and build a paper
  # (examples/latex/) that typesets the figures' labels (--latex, and --overlay's TikZ picture)
  # with pdflatex.
  poppler-utils librsvg2-bin texlive-latex-base texlive-pictures
  # The web pages' tests open them in headless Chromium (WebGL through SwiftShader).
  chromium
  # What rotviz draws through, loaded at run time: EGL with Mesa's drivers (llvmpipe)...
  libegl1 libegl-mesa0 libgl1-mesa-dri
)
# ...and OSMesa, the default where the release has it (Mesa removed it in 25.1: Debian 14 has
# none, and rotviz draws through EGL there); real models of many formats (OBJ, PLY, COLLADA,
# glTF, STL, 3DS) for the meshes' tests, where the release packages them (the test says when
# it skips); Slurm and munge, for the test that runs docs/scheduling.md's job arrays on a Slurm
# of one node (it starts its own daemons: the packages' services are not used).
optional=(libosmesa6 assimp-testmodels slurm-wlm munge)

# The commands' output is taken whole before grep reads it: under pipefail, `apt-cache policy
# | grep -q` fails when grep stops at its match and apt-cache dies of SIGPIPE writing the rest
# (libosmesa6's long version table), and OSMesa was then never installed.
installed() {
  local status
  status="$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" || true
  [[ "$status" == *"install ok installed"* ]]
}
# Whether apt knows a version of the package to install (from the lists apt-get update keeps).
available() {
  local policy
  policy="$(apt-cache policy "$1" 2>/dev/null)" || true
  grep -q 'Candidate: [^(]' <<<"$policy"
}
# Package lists, plain or compressed (Packages.lz4 where apt is set to keep them so).
have_lists() {
  compgen -G '/var/lib/apt/lists/*_Packages*' >/dev/null
}

# --list: print the packages, one a line, and install nothing (scripts/check-deps.sh reads them).
if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${packages[@]}"
  for package in "${optional[@]}"; do
    if installed "$package" || available "$package"; then
      echo "$package"
    fi
  done
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  installed "$package" || missing+=("$package")
done
# An optional package is missing where the release has it; with no package lists yet, that is
# known only after apt-get update.
unknown=()
for package in "${optional[@]}"; do
  if ! installed "$package"; then
    if ! have_lists; then
      unknown+=("$package")
    elif available "$package"; then
      missing+=("$package")
    fi
  fi
done

if [ "${#missing[@]}" -eq 0 ] && [ "${#unknown[@]}" -eq 0 ]; then
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
# After the update, every optional package not installed, not only those the lists did not know
# before: lists older than the archive may lack one (a fresh machine's did, and OSMesa was left
# out while the rest was installed).
for package in "${optional[@]}"; do
  if ! installed "$package" && available "$package" && [[ " ${missing[*]} " != *" $package "* ]]; then
    missing+=("$package")
  fi
done
if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi
echo "rotviz setup: installing ${missing[*]}" >&2
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
