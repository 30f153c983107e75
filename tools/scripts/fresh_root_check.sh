#!/usr/bin/env bash
# CI stage: README's main command on a fresh, minimal Debian 12 root, the way a new
# user's machine (or a container) has it. CI's own machine already carries packages
# that such a root lacks, so only this stage shows a missing install step.
#
#   tools/scripts/fresh_root_check.sh
#
# The pristine root (debootstrap --variant=minbase bookworm) is cached as a tarball
# in $DELTASEEK_CACHE_DIR (default /var/cache/deltaseek), outside every checkout, and
# reused while the machine keeps it. Each run unpacks a copy, clones the checked-out
# commit into it beside a copy of ../shared, and runs tools/scripts/run_study.sh there
# as root, which must install and build everything it needs by itself.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
cache="${DELTASEEK_CACHE_DIR:-/var/cache/deltaseek}"
tarball="$cache/bookworm-minbase.tar"

if [[ $(id -u) -ne 0 ]]; then
  echo "fresh-root: needs root (debootstrap and chroot)" >&2
  exit 1
fi
for tool in debootstrap git; do
  if ! command -v "$tool" >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      debootstrap git >/dev/null
  fi
done

mkdir -p "$cache"
if [[ ! -s "$tarball" ]]; then
  echo "fresh-root: building a minimal bookworm root (cached in $tarball)" >&2
  staging="$(mktemp -d "$cache/root.XXXXXX")"
  debootstrap --variant=minbase bookworm "$staging" >"$cache/debootstrap.log" 2>&1 || {
    tail -n 20 "$cache/debootstrap.log" >&2
    rm -rf "$staging"
    exit 1
  }
  tar -C "$staging" -cf "$tarball.part" . && mv "$tarball.part" "$tarball"
  rm -rf "$staging"
fi

work="$(mktemp -d /var/tmp/deltaseek-fresh-root.XXXXXX)"
root="$work/root"
cleanup() {
  umount "$root/proc" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$root"
tar -C "$root" -xf "$tarball"
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"

mkdir -p "$root/work"
git clone -q "$repo" "$root/work/deltaseek"
git -C "$root/work/deltaseek" checkout -q "$(git -C "$repo" rev-parse HEAD)"
if [[ -d "$repo/../shared" ]]; then cp -a "$repo/../shared" "$root/work/shared"; fi

start=$(date +%s)
# The README's main command, exactly; PATH as a fresh root's login shell has it.
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin \
  /bin/bash -c 'cd /work/deltaseek && bash tools/scripts/run_study.sh --quiet'
for file in study.json study.csv study.md index.html; do
  if [[ ! -s "$root/work/deltaseek/out/hall_b/$file" ]]; then
    echo "fresh-root: out/hall_b/$file was not written" >&2
    exit 1
  fi
done
echo "fresh-root: README's main command passed on a minimal bookworm root in" \
  "$(($(date +%s) - start)) s"
