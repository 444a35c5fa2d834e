#!/usr/bin/env bash
# Checks rotviz the way a new user meets it on a Debian release: a debootstrap'ed minbase
# system of that release (nothing installed beyond it but git, which the user cloned with), a
# fresh clone of this checkout's HEAD in it, and README's two commands run there from another
# folder: scripts/demo.sh (the default figure) and scripts/test.sh (the suites). With --ci,
# .ci/run as well (style checks and fuzz targets); with --release-only, the release build and
# suite instead of test.sh's two (about a third of the time: for a change that touches no
# output format). Needs root, debootstrap and Debian's archive.
#
# Usage: scripts/check-release.sh bookworm|trixie|sid [--ci] [--release-only] [--fresh]
#   The system is kept under ${ROTVIZ_RELEASE_ROOT:-/var/tmp/rotviz-release}/SUITE for the next
#   run (--fresh makes it anew); the clone in it is always new. Logs: SUITE.log beside it.
set -euo pipefail
suite="${1:-}"
case "$suite" in
  bookworm|trixie|sid) ;;
  *) echo "usage: scripts/check-release.sh bookworm|trixie|sid [--ci] [--release-only] [--fresh]" >&2
     exit 2 ;;
esac
shift
ci=0
fresh=0
release_only=0
for arg in "$@"; do
  case "$arg" in
    --ci) ci=1 ;;
    --release-only) release_only=1 ;;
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
  for point in dev/pts dev proc sys; do
    mountpoint -q "$target/$point" && umount -l "$target/$point" || true
  done
}
trap unmount EXIT

if [ "$fresh" -eq 1 ] || [ ! -x "$target/usr/bin/apt-get" ] || [ ! -f "$target/.rotviz-ready" ]; then
  unmount
  rm -rf "$target"
  echo "== debootstrap --variant=minbase $suite =="
  debootstrap --variant=minbase "$suite" "$target" "$mirror"
  touch "$target/.rotviz-ready"
fi
cp /etc/resolv.conf "$target/etc/resolv.conf"
# sid's Release file is valid for a week; a mirror or snapshot that lags behind serves one that
# has expired, which apt then refuses. The check is of rotviz, not of the mirror's age.
if [ "$suite" = "sid" ]; then
  echo 'Acquire::Check-Valid-Until "false";' >"$target/etc/apt/apt.conf.d/99rotviz-check-release"
fi
mount -t proc proc "$target/proc"
mount -t sysfs sys "$target/sys"
mount --bind /dev "$target/dev"
mount --bind /dev/pts "$target/dev/pts"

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
steps="$steps$tests
"
if [ "$ci" -eq 1 ]; then
  steps="$steps
echo \"== .ci/run ==\"
cd /root/rotviz && CI=true bash .ci/run
"
fi
echo "== $suite: rotviz $commit in a minbase chroot =="
start=$(date +%s)
if chroot "$target" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
     /bin/bash -c "$steps"; then
  echo "== $suite: passed in $(( $(date +%s) - start )) s (rotviz $commit) =="
else
  status=$?
  echo "== $suite: FAILED (exit $status) after $(( $(date +%s) - start )) s (rotviz $commit) ==" >&2
  exit 1
fi
