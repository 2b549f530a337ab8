#!/usr/bin/env bash
# `apt install ./benchlog_<version>_amd64.deb` on a fresh Debian 12, as a user would, in a
# chroot: the package's Depends pull everything the programs, the Python module and the
# CMake package need, and nothing else has to be installed by hand.
#
#   scripts/check_deb_install.sh BUILD_DIR [CHROOT]
#
# BUILD_DIR: a configured and built tree (cpack -G DEB runs there). CHROOT: an existing
# minimal Debian 12 root to copy (default: one made with debootstrap --variant=minbase, which
# needs the network and about 3 minutes). Needs root (chroot, mount). Not part of the test
# suite (network, minutes); the test python_deb checks the package's contents offline.
set -euo pipefail

build=$(cd "${1:?usage: $0 BUILD_DIR [CHROOT]}" && pwd)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-deb-install-XXXXXX")
root="$work/root"
cleanup() {
  for m in proc dev/pts dev; do umount "$root/$m" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

if [[ -n ${2:-} ]]; then
  cp -a "$2" "$root"
else
  command -v debootstrap > /dev/null || { echo "debootstrap is missing: apt-get install -y debootstrap" >&2; exit 2; }
  debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian > "$work/debootstrap.log"
fi

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" > "$work/cpack.log")
deb=$(ls "$work"/out/benchlog_*.deb)
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb -f "$deb" Depends | sed 's/^/Depends: /'
cp "$deb" "$root/tmp/"
mkdir -p "$root/tmp/checks"
cp -r "$here/examples/emit_log" "$root/tmp/checks/emit_log"
cp "$here/fixtures/valid/ompl-1.6-two-planners.log" "$root/tmp/checks/"
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"

in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root DEBIAN_FRONTEND=noninteractive bash -c "$1"; }
in_root "apt-get update -qq && apt-get install -y -qq /tmp/$(basename "$deb") > /tmp/apt.log 2>&1 || { tail -20 /tmp/apt.log; exit 1; }"
echo "apt install: ok ($(in_root "dpkg -l | grep -c '^ii'") packages in the root)"
in_root "benchlog --version && benchlog validate /tmp/checks/ompl-1.6-two-planners.log && benchlog merge -q -d /tmp/checks/one.db /tmp/checks/ompl-1.6-two-planners.log && benchlog export /tmp/checks/one.db --to csv -o /tmp/checks/csv && ls /tmp/checks/csv"
in_root "benchlog-produce --version"
in_root "cd /tmp && python3 -c 'import benchlog; r = benchlog.validate(\"/tmp/checks/ompl-1.6-two-planners.log\"); print(\"import benchlog:\", benchlog.__version__, \"valid\" if r.valid else \"invalid\")'"
# find_package(benchlog) with only the package and a compiler (the one missing piece a
# C++ user adds): examples/emit_log builds and its log conforms.
in_root "apt-get install -y -qq g++ cmake make > /tmp/apt-cxx.log 2>&1 || { tail -20 /tmp/apt-cxx.log; exit 1; }"
in_root "cmake -S /tmp/checks/emit_log -B /tmp/checks/emit_log/build -DCMAKE_BUILD_TYPE=Release > /tmp/cmake.log && cmake --build /tmp/checks/emit_log/build > /tmp/build.log && /tmp/checks/emit_log/build/emit_log /tmp/checks/toy.log 3 && benchlog conform --strict /tmp/checks/toy.log"
echo "all checks passed"
