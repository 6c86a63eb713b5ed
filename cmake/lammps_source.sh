#!/usr/bin/env bash
# A LAMMPS release's source tree, from Debian's source package (the orig tarball, SHA-256
# checked), unpacked in a cache; prints the tree's path.
#
#   bash cmake/lammps_source.sh RELEASE [CACHE]      RELEASE: 20250204 (pinned) | 20260704
#
# The tarball is taken from the archives this machine's apt is configured with (as apt reports
# them: apt-get indextargets), trying each archive's pool in the components main and universe,
# so it works on Debian and on systems derived from it whose archive carries the release. With
# no apt, or no archive that has it, put the tarball into CACHE yourself (the message names it).
set -euo pipefail

release=${1:?"usage: lammps_source.sh RELEASE [CACHE] (RELEASE: 20250204 or 20260704)"}
cache=${2:-${DLSM_CACHE:-$HOME/.cache/dlsm}}
case "$release" in
  # the tarball, its SHA-256, and the tree's directory in the cache
  20250204)
    tarball=lammps_20250204+dfsg.1.orig.tar.xz
    sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    dir=lammps-4Feb2025 ;;    # the tarball's own top directory
  20260704)
    tarball=lammps_20260704+dfsg.orig.tar.gz
    sha256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    dir=lammps-20260704 ;;    # the tarball has none: unpacked into this one
  *) echo "lammps_source.sh: unknown release '$release' (allowed: 20250204, 20260704)" >&2; exit 2 ;;
esac

mkdir -p "$cache"
tree=$cache/$dir
if [ -f "$tree/cmake/CMakeLists.txt" ]; then echo "$tree"; exit 0; fi

if ! echo "$sha256  $cache/$tarball" | sha256sum -c --status 2>/dev/null; then
  archives=""
  if command -v apt-get > /dev/null; then
    archives=$(apt-get indextargets --format '$(REPO_URI)' 'Created-By: Packages' 2>/dev/null | sort -u)
  fi
  found=0
  for uri in $archives; do
    for component in main universe; do
      url="${uri%/}/pool/$component/l/lammps/$tarball"
      if curl -fsSL -o "$cache/$tarball.part" "$url" 2>/dev/null; then
        mv "$cache/$tarball.part" "$cache/$tarball"
        found=1
        break 2
      fi
    done
  done
  rm -f "$cache/$tarball.part"
  if [ $found -eq 0 ]; then
    echo "lammps_source.sh: none of the archives of this machine's apt sources has $tarball" \
      "(tried: ${archives:-no apt here}); download it from a Debian archive's pool/main/l/lammps/" \
      "into $cache yourself, or give your own LAMMPS tree (setup.sh --lammps DIR)" >&2
    exit 1
  fi
  echo "$sha256  $cache/$tarball" | sha256sum -c --status \
    || { echo "lammps_source.sh: checksum mismatch for $cache/$tarball" >&2; rm -f "$cache/$tarball"; exit 1; }
fi
if [ "$dir" = lammps-4Feb2025 ]; then
  tar -C "$cache" -xf "$cache/$tarball"
else
  mkdir -p "$tree.part"
  tar -C "$tree.part" -xf "$cache/$tarball"
  mv "$tree.part" "$tree"
fi
echo "$tree"
