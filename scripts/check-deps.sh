#!/usr/bin/env bash
# Every header and library a build uses must come from a Debian package that scripts/setup.sh
# installs, or that one of those pulls in (zlib1g-dev was missing from setup.sh,
# and a development machine had it through something else, so CI stayed green while a bare
# Debian failed to link). Reads the build's own record: the compiler's dependency files (as
# ninja keeps them, `ninja -t deps`) and the link lines (`ninja -t commands`), finds each
# file's package with `dpkg -S`, and the packages setup.sh brings with
# `apt-cache depends --recurse --installed`. Fails naming each file and the package to add.
#
# Usage: scripts/check-deps.sh [BUILD_DIR]   (default build/release, configured and built)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
[ -f "$build/build.ninja" ] || { echo "check-deps: $build is not a built ninja tree" >&2; exit 2; }
build="$(cd "$build" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The files: headers from the dependency records, libraries from the link lines (-lNAME
# resolved as the linker would, through the compiler's search path). Files of the source or
# build tree are the project's own. A relative path is relative to the build folder (the
# compiler cache hands the compiler paths under the source tree that way).
ninja -C "$build" -t deps | sed -n 's/^    //p' | sed "s#^\([^/]\)#$build/\1#" >"$work/files"
ninja -C "$build" -t commands | { grep -E ' -o [^ ]+' || true; } | tr ' ' '\n' |
  { grep -E '^(-l[^ ]+|/[^ ]+\.(so|a)(\.[0-9.]+)?)$' || true; } | sort -u >"$work/libraries"
while read -r item; do
  case "$item" in
    -l*) name="${item#-l}"
         for candidate in "lib$name.so" "lib$name.a"; do
           path="$(c++ -print-file-name="$candidate")"
           if [ "$path" != "$candidate" ]; then echo "$path"; break; fi
         done ;;
    *) echo "$item" ;;
  esac
done <"$work/libraries" >>"$work/files"
sed -e ':a' -e 's#/[^/]*/\.\./#/#' -e 'ta' "$work/files" | grep -v -e "^$root/" -e "^$build/" |
  sort -u >"$work/system"

# Which package owns each file, from dpkg's file lists in one pass (dpkg -S per file takes
# minutes): each file as written and with symlinks resolved, with and without /usr (usrmerge:
# /lib is /usr/lib, so a file may be listed under either).
while read -r file; do
  for alt in "$file" "$(readlink -f "$file")" "${file#/usr}" "/usr$file"; do
    printf '%s\t%s\n' "$alt" "$file"
  done
done <"$work/system" | sort -u >"$work/candidates"
cut -f1 "$work/candidates" | sort -u >"$work/patterns"
grep -H -x -F -f "$work/patterns" /var/lib/dpkg/info/*.list |
  sed 's#^/var/lib/dpkg/info/\([^:]*\)\(:[^.]*\)\?\.list:#\1\t#' | sort -u >"$work/owned"
# file -> its packages, one "file<TAB>package" a line
join -t $'\t' -1 1 -2 2 <(sort -t $'\t' -k1,1 "$work/candidates") \
  <(awk -F'\t' '{print $1 "\t" $2}' "$work/owned" | sort -t $'\t' -k2,2) -o 1.2,2.1 |
  sort -u >"$work/owners"

mapfile -t wanted < <("$root/scripts/setup.sh" --list)
apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts \
  --no-breaks --no-replaces --no-enhances "${wanted[@]}" 2>/dev/null |
  sed -n 's/^ *\(|\)\?\(Pre\)\?Depends: //p; /^[a-z0-9]/p' | sed 's/[<>]//g; s/:.*//' |
  sort -u >"$work/allowed"
printf '%s\n' "${wanted[@]}" >>"$work/allowed"
sort -u -o "$work/allowed" "$work/allowed"

# Each file with its owners, judged in one awk: "missing" (no package owns it) or the owners
# when none of them is allowed.
problems="$(awk -F'\t' '
  FILENAME == ARGV[1] { allowed[$1] = 1; next }
  FILENAME == ARGV[2] { sep = ($1 in owners) ? "," : ""; owners[$1] = owners[$1] sep $2
                        if ($2 in allowed) ok[$1] = 1; next }
  !($1 in owners) { print $1 "\t" "-"; next }
  !($1 in ok) { print $1 "\t" owners[$1] }
' "$work/allowed" "$work/owners" "$work/system")"
checked="$(wc -l <"$work/system")"
if [ -n "$problems" ]; then
  while IFS=$'\t' read -r file packages; do
    if [ "$packages" = "-" ]; then
      echo "check-deps: $file: used by the build, but no Debian package owns it" >&2
    else
      echo "check-deps: $file: from $packages, which scripts/setup.sh neither installs nor" \
           "pulls in: add ${packages%%,*} to its packages" >&2
    fi
  done <<<"$problems"
  echo "check-deps: $(wc -l <<<"$problems") of $checked files the build uses come from" \
       "packages setup.sh lacks" >&2
  exit 1
fi
echo "check-deps: the $checked system files the build uses all come from setup.sh's packages"
