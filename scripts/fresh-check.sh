#!/usr/bin/env bash
# Checks the README's promise on a fresh machine: makes a minimal Debian 12
# root (debootstrap --variant=minbase bookworm: no compiler, CMake, Ninja or
# Python), copies this checkout in, and runs there the README's two commands,
# `bash scripts/render-cornell-box.sh` once and `bash scripts/test.sh` RUNS
# times in a row, printing how long each took. Needs root and the network
# access to the package mirror that this machine's apt sources name.
# Usage: scripts/fresh-check.sh [--runs N] [--keep] [DIR]
#   DIR     where the root is made (default: a new folder under /var/tmp)
#   --runs  how many times the test command runs (default 1; 0: the render only)
#   --keep  leave the root in place afterwards (default: removed)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
runs=1 keep=no root=
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=${2:?--runs needs a count}; shift 2 ;;
    --keep) keep=yes; shift ;;
    -*) echo "fresh-check: unknown option '$1' (see the usage at the top of $0)" >&2; exit 64 ;;
    *) root=$1; shift ;;
  esac
done
[[ $runs =~ ^[0-9]+$ ]] || { echo "fresh-check: --runs must be a count from 0, not '$runs'" >&2; exit 64; }
[ "$(id -u)" -eq 0 ] || { echo "fresh-check: debootstrap and chroot need root" >&2; exit 1; }
if ! command -v debootstrap >/dev/null; then
  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap
fi
[ -n "$root" ] || root=$(mktemp -d /var/tmp/xilight-fresh.XXXXXX)
[ -z "$(ls -A "$root" 2>/dev/null)" ] || { echo "fresh-check: $root is not empty" >&2; exit 64; }

cleanup() {
  local m
  for m in dev/pts dev proc sys; do mountpoint -q "$root/$m" && umount -l "$root/$m"; done
  # Never remove through a mount that is still there (/dev is this machine's).
  if [ $keep = yes ] || grep -q " $root/" /proc/mounts; then
    echo "fresh-check: the root is kept in $root"
  else
    rm -rf --one-file-system "$root"
  fi
}
trap cleanup EXIT

# The mirror this machine installs from, so the root installs from it too.
mirror=$(sed -n 's/^URIs: *\([^ ]*\).*/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n 1)
[ -n "$mirror" ] || mirror=$(sed -n 's/^deb \(\[[^]]*\] \)\{0,1\}\([^ ]*\) bookworm .*/\2/p' /etc/apt/sources.list 2>/dev/null | head -n 1)
[ -n "$mirror" ] || mirror=http://deb.debian.org/debian
start=$SECONDS
debootstrap --variant=minbase bookworm "$root" "$mirror" >"$root.debootstrap.log" 2>&1 ||
  { echo "fresh-check: debootstrap failed; its log: $root.debootstrap.log" >&2; exit 1; }
rm -f "$root.debootstrap.log"
echo "fresh-check: minimal bookworm root in $root ($((SECONDS - start)) s, $(chroot "$root" dpkg-query -W | wc -l) packages)"

# This machine's own network settings, as a fresh machine on its network
# would have them: apt's sources and fetch settings, pip's configuration, and
# the certificate authorities it adds (a proxy's, say), which the root's
# ca-certificates keeps in its bundle when it is installed.
cp -a /etc/apt/sources.list* "$root/etc/apt/" 2>/dev/null || true
find "$root/etc/apt/sources.list.d" -name '*.disabled*' -delete 2>/dev/null || true
for conf in /etc/apt/apt.conf.d/*; do
  grep -q '^Acquire::' "$conf" 2>/dev/null && cp "$conf" "$root/etc/apt/apt.conf.d/"
done
[ -f /etc/pip.conf ] && cp /etc/pip.conf "$root/etc/"
if [ -d /usr/local/share/ca-certificates ]; then
  mkdir -p "$root/usr/local/share/ca-certificates"
  cp -a /usr/local/share/ca-certificates/. "$root/usr/local/share/ca-certificates/"
fi
if [ -f /etc/ssl/certs/ca-certificates.crt ]; then
  mkdir -p "$root/etc/ssl/certs"
  cp /etc/ssl/certs/ca-certificates.crt "$root/etc/ssl/certs/"
fi

# The checkout's files as a clone would have them: what git tracks or would
# track, without build/ or .venv/.
mkdir -p "$root/root/xilight"
git -C "$src" ls-files -z --cached --others --exclude-standard |
  tar -C "$src" --null --ignore-failed-read -T - -cf - 2>/dev/null | tar -C "$root/root/xilight" -xf -
[ -z "$(git -C "$src" status --porcelain)" ] ||
  echo "fresh-check: note: the checkout has uncommitted changes; they are copied too"

mount -t proc proc "$root/proc"
mount -t sysfs sys "$root/sys"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"

in_root() {  # in_root COMMAND: runs it in the checkout, with a fresh login's environment
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin bash -c "cd /root/xilight && $1"
}
status=0
step() {  # step NAME COMMAND
  local begin=$SECONDS code=0
  in_root "$2" >"$root/root/$1.log" 2>&1 || code=$?
  local summary
  summary=$(grep -E 'tests passed|tests failed' "$root/root/$1.log" | tail -n 1 || true)
  echo "fresh-check: $2: exit $code, $((SECONDS - begin)) s${summary:+ ($summary)}"
  if [ $code -ne 0 ]; then
    status=1
    echo "fresh-check: the last lines of its log (/root/$1.log in the root):"
    tail -n 30 "$root/root/$1.log" | sed 's/^/    /'
  fi
}
step render "bash scripts/render-cornell-box.sh"
[ -s "$root/root/xilight/cornell_box.png" ] || { echo "fresh-check: no cornell_box.png was rendered"; status=1; }
for run in $(seq 1 "$runs"); do
  step "test-$run" "bash scripts/test.sh"
done
echo "fresh-check: $([ $status -eq 0 ] && echo passed || echo FAILED) in $((SECONDS - start)) s"
exit $status
