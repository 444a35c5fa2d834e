#!/usr/bin/env bash
# Builds rotviz's Debian packages for the release this machine runs: rotviz (the program),
# librotviz-dev (libraries, headers, the CMake package) and python3-rotviz (the Python
# package), with CPack (cmake/Packaging.cmake), into build/packages/, then checks each with
# lintian (its errors fail the script; its warnings are printed). docs/packages.md tells more.
#
# Usage: scripts/package.sh        (installs what is missing, like scripts/setup.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/setup.sh

# What rotviz opens with dlopen, as dependencies: OSMesa where the release has it (apt then
# installs it alone), else EGL with Mesa's drivers (Mesa 25.1 removed OSMesa; Debian 14 has
# none).
policy="$(apt-cache policy libosmesa6 2>/dev/null)" || true
if grep -q 'Candidate: [^(]' <<<"$policy"; then
  gl="libosmesa6 | libegl1, libosmesa6 | libegl-mesa0, libosmesa6 | libgl1-mesa-dri"
else
  gl="libegl1, libegl-mesa0, libgl1-mesa-dri"
fi

# Debian's build flags (hardening: stack protector, fortify, relro and now), without -g: the
# packages are stripped.
cxxflags="$(DEB_CXXFLAGS_MAINT_STRIP=-g dpkg-buildflags --get CXXFLAGS) $(dpkg-buildflags --get CPPFLAGS)"
ldflags="$(dpkg-buildflags --get LDFLAGS)"
build=build/package
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DROTVIZ_BUILD_TESTS=OFF \
  -DCMAKE_INSTALL_PREFIX=/usr -DROTVIZ_PACKAGE_GL_DEPENDS="$gl" \
  -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$ldflags" -DCMAKE_MODULE_LINKER_FLAGS="$ldflags" >/dev/null
cmake --build "$build"
rm -rf build/packages
mkdir -p build/packages
(cd "$build" && cpack -G DEB -B "$root/build/packages" >/dev/null)
rm -rf build/packages/_CPack_Packages
debs=(build/packages/*.deb)
echo "rotviz package: built ${debs[*]}"

# lintian: errors fail, warnings are listed.
status=0
for deb in "${debs[@]}"; do
  report="$(lintian --allow-root --tag-display-limit 0 "$deb" 2>&1)" || true
  if [ -n "$report" ]; then
    echo "$report"
  fi
  if grep -q '^E: ' <<<"$report"; then
    status=1
  fi
done
if [ "$status" -ne 0 ]; then
  echo "rotviz package: lintian found errors" >&2
fi
exit "$status"
