#!/usr/bin/env bash
# Checks rotviz the way a new user meets it on a Debian release: a debootstrap'ed minbase
# system of that release (nothing installed beyond it but git, which the user cloned with), a
# fresh clone of this checkout's HEAD in it, and README's two commands run there from another
# folder: scripts/demo.sh (the default figure) and scripts/test.sh (the suites). With --ci,
# .ci/run as well (style checks and fuzz targets); with --release-only, the release build and
# suite instead of test.sh's two (about a third of the time: for a change that touches no
# output format). With --packages, then the Debian packages as a user meets them:
# scripts/package.sh builds them there, and a second minbase system of the release (SUITE-user,
# which never sees rotviz's build) installs them with `apt-get install ./rotviz_*.deb …`, runs
# rotviz render (PNG, PDF, the web page and glTF), animate and diff, `import rotviz` and a CMake
# project on find_package(rotviz) from an empty folder, and checks that `apt-get remove` leaves
# none of their files behind. --packages-only does that without the suite.
# Needs root, debootstrap and Debian's archive.
#
# Usage: scripts/check-release.sh bookworm|trixie|sid [--ci] [--release-only]
#          [--packages|--packages-only] [--fresh]
#   The system is kept under ${ROTVIZ_RELEASE_ROOT:-/var/tmp/rotviz-release}/SUITE for the next
#   run (--fresh makes it anew); the clone in it is always new. Logs: SUITE.log beside it.
set -euo pipefail
suite="${1:-}"
case "$suite" in
  bookworm|trixie|sid) ;;
  *) echo "usage: scripts/check-release.sh bookworm|trixie|sid [--ci] [--release-only] [--packages|--packages-only] [--fresh]" >&2
     exit 2 ;;
esac
shift
ci=0
fresh=0
release_only=0
packages=0
for arg in "$@"; do
  case "$arg" in
    --ci) ci=1 ;;
    --release-only) release_only=1 ;;
    --packages) packages=1 ;;
    --packages-only) packages=2 ;;
    --fresh) fresh=1 ;;
    *) echo "check-release: unknown argument $arg" >&2; exit 2 ;;
  esac
done
[ "$(id -u)" -eq 0 ] || { echo "check-release: needs root (debootstrap, chroot)" >&2; exit 2; }
command -v debootstrap >/dev/null || { echo "check-release: needs debootstrap (apt-get install debootstrap)" >&2; exit 2; }
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
base="${ROTVIZ_RELEASE_ROOT:-/var/tmp/rotviz-release}"
target="$base/$suite"
mirror="${ROTVIZ_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
mkdir -p "$base"

unmount() {
  for point in dev/pts dev proc sys/fs/cgroup sys; do
    mountpoint -q "$target/$point" && umount -l "$target/$point" || true
  done
}
trap unmount EXIT

# The minbase system at $target, made by debootstrap where it is missing (or with --fresh), with
# the host's resolver and the kernel's file systems mounted; `what` names it in the log.
prepare() {  # what
  if [ "$fresh" -eq 1 ] || [ ! -x "$target/usr/bin/apt-get" ] || [ ! -f "$target/.rotviz-ready" ]; then
    unmount
    rm -rf "$target"
    echo "== debootstrap --variant=minbase $suite$1 =="
    debootstrap --variant=minbase "$suite" "$target" "$mirror"
    touch "$target/.rotviz-ready"
  fi
  cp /etc/resolv.conf "$target/etc/resolv.conf"
  # sid's Release file is valid for a week; a mirror or snapshot that lags behind serves one
  # that has expired, which apt then refuses. The check is of rotviz, not of the mirror's age.
  if [ "$suite" = "sid" ]; then
    echo 'Acquire::Check-Valid-Until "false";' >"$target/etc/apt/apt.conf.d/99rotviz-check-release"
  fi
  mount -t proc proc "$target/proc"
  mount -t sysfs sys "$target/sys"
  # The host's cgroups, as a user's machine has them (Debian 12's slurmd will not start without).
  if mountpoint -q /sys/fs/cgroup; then
    mount --rbind /sys/fs/cgroup "$target/sys/fs/cgroup"
  fi
  mount --bind /dev "$target/dev"
  mount --bind /dev/pts "$target/dev/pts"
}
prepare ""

rm -rf "$target/root/rotviz" "$target/root/elsewhere"
git clone -q "$repo" "$target/root/rotviz"
commit="$(git -C "$repo" rev-parse --short HEAD)"
steps='
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends git >/dev/null
cd /root && mkdir -p elsewhere && cd elsewhere
echo "== scripts/demo.sh (from another folder) =="
/root/rotviz/scripts/demo.sh
test -s rotviz.png
'
if [ "$release_only" -eq 1 ]; then
  tests='echo "== the release build and suite =="
cd /root/rotviz
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release --parallel "$(nproc)"'
else
  tests='echo "== scripts/test.sh =="
/root/rotviz/scripts/test.sh'
fi
if [ "$packages" -eq 2 ]; then
  tests=""
fi
steps="$steps$tests
"
if [ "$packages" -ge 1 ]; then
  steps="$steps
echo \"== scripts/package.sh ==\"
cd /root/rotviz && scripts/package.sh
"
fi
if [ "$ci" -eq 1 ]; then
  steps="$steps
echo \"== .ci/run ==\"
cd /root/rotviz && CI=true bash .ci/run
"
fi
echo "== $suite: rotviz $commit in a minbase chroot =="
start=$(date +%s)
if ! chroot "$target" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
     /bin/bash -c "$steps"; then
  status=$?
  echo "== $suite: FAILED (exit $status) after $(( $(date +%s) - start )) s (rotviz $commit) ==" >&2
  exit 1
fi
if [ "$packages" -ge 1 ]; then
  # The packages as a user meets them: a second minbase system of the release, which has
  # nothing of rotviz's build (kept as debootstrap made it: what the check installs is purged
  # after it), the packages installed with apt-get from their files, and each one's files gone
  # once they are removed.
  unmount
  target="$base/$suite-user"
  prepare " (the user's system)"
  rm -rf "$target/root/debs" "$target/root/empty"
  mkdir -p "$target/root/debs" "$target/root/empty"
  cp "$base/$suite/root/rotviz/build/packages/"*.deb "$target/root/debs/"
  cp -r "$repo/examples/image-test" "$target/root/empty/image-test"
  cp -r "$repo/examples/scenes" "$target/root/empty/scenes"
  user_steps='
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
installed() { dpkg-query -W -f "\${db:Status-Abbrev}\${Package}\n" | awk "\$1 == \"ii\" {print \$2}" | sort; }
before="$(installed)"
cd /root/debs
echo "== apt-get install ./*.deb (the user'"'"'s system: minbase and nothing else) =="
apt-get install -y --no-install-recommends ./rotviz_*.deb ./librotviz-dev_*.deb ./python3-rotviz_*.deb \
  | grep -E "^(The following NEW|  [a-z0-9])" || true
cd /root/empty
echo "== the installed program, from an empty folder =="
command -v rotviz
rotviz --version
rotviz render --verbose && test -s rotviz.png
rotviz render -o fig.pdf && head -c 5 fig.pdf | grep -q "%PDF-"
rotviz render -o fig.html && grep -q "id=\"rotviz-data\"" fig.html && ! grep -q "src=\"http" fig.html
rotviz render -o fig.glb && head -c 4 fig.glb | grep -q "glTF"
rotviz animate --size 320x240 --frames 6 -o "f_%02d.png" && test "$(ls f_*.png | wc -l)" -eq 6
rotviz render --size 320x240 -o a.png && rotviz render --size 320x240 --view -118,25 -o b.png
rotviz diff a.png b.png || [ $? -eq 1 ]
python3 -c "import rotviz; s = rotviz.Scene(size=(160, 120)); assert s.image().shape == (120, 160, 4); print(\"import rotviz:\", rotviz.__file__, round(rotviz.solve().angle_deg, 2))"
echo "== a CMake project on the installed librotviz-dev (with a compiler installed for it) =="
apt-get install -y -qq --no-install-recommends g++ ninja-build >/dev/null
cmake -S image-test -B project-build -G Ninja >/dev/null && cmake --build project-build >/dev/null
ctest --test-dir project-build --output-on-failure | tail -n 3
echo "== apt-get remove =="
files="$(for deb in /root/debs/*.deb; do dpkg-deb -c "$deb" | awk "{print substr(\$6, 2)}" | grep -v "/\$"; done)"
apt-get remove -y -qq rotviz librotviz-dev python3-rotviz >/dev/null
left=""
for file in $files; do [ -e "$file" ] && left="$left $file"; done
[ ! -e /usr/lib/python3/dist-packages/rotviz ] || left="$left /usr/lib/python3/dist-packages/rotviz"
if [ -n "$left" ]; then echo "left behind:$left" >&2; exit 1; fi
echo "removed: none of the packages'"'"' files is left"
# Back to minbase for the next run: what the packages and the project pulled in is purged.
after="$(installed)"
extra="$(comm -13 <(echo "$before") <(echo "$after"))"
if [ -n "$extra" ]; then apt-get purge -y -qq $extra >/dev/null || true; fi
rm -rf /root/empty /root/debs
'
  if ! chroot "$target" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
       /bin/bash -c "$user_steps"; then
    echo "== $suite: the packages FAILED after $(( $(date +%s) - start )) s (rotviz $commit) ==" >&2
    exit 1
  fi
fi
echo "== $suite: passed in $(( $(date +%s) - start )) s (rotviz $commit) =="
