#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds LAMMPS from Debian's own source package with bagnold's flags, so that
# tests/bench/chute_vs_lammps.sh compares like with like (Debian's lammps binary is -O2 generic x86-64).
#
#   cluster/build_lammps.sh [native|x86-64-v3 ...]     (default: native x86-64-v3)
#
# Each target T gets -O3 -march=T -DNDEBUG (bagnold's release / portable flags), one static lmp with
# MPI and only the GRANULAR package (tests/bench/chute.lmp: pair gran/hooke/history; atom_style sphere,
# fix nve/sphere, fix gravity and compute erotate/sphere are core), no OpenMP, no image libraries.
# Cache: $BAGNOLD_CACHE (default ~/.cache/bagnold)/lammps/<version>/{src,<T>/}; <T>/lmp, <T>/build.log,
# <T>/stamp (version + flags + compiler). A target whose stamp matches is skipped.
set -euo pipefail

targets=("$@")
((${#targets[@]})) || targets=(native x86-64-v3)
cache=${BAGNOLD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/bagnold}/lammps
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"

# apt-get source needs a deb-src line for the release's main component; Debian 12 ships deb822
# /etc/apt/sources.list.d/debian.sources with "Types: deb" only.
if ! apt-get source --print-uris lammps >/dev/null 2>&1; then
  . /etc/os-release
  echo "build_lammps: enabling deb-src for $VERSION_CODENAME main"
  echo "deb-src http://deb.debian.org/debian $VERSION_CODENAME main" |
    $sudo tee /etc/apt/sources.list.d/bagnold-deb-src.list >/dev/null
  $sudo apt-get update -qq
fi
mkdir -p "$cache"
exec 9>"$cache/.lock"
flock 9  # one build at a time: a second caller waits, then finds the first one's stamp
version=$(apt-get source --print-uris lammps 2>/dev/null | awk '/\.dsc/ { print $2 }' | sed 's/^lammps_//; s/\.dsc$//')
[[ -n $version ]] || { echo "build_lammps: no LAMMPS source package found" >&2; exit 1; }
base=$cache/$version
if [[ ! -d $base/src/cmake ]]; then
  echo "build_lammps: fetching Debian source lammps $version into $base/src"
  rm -rf "$base/fetch" && mkdir -p "$base/fetch"
  (cd "$base/fetch" && apt-get source -qq lammps >/dev/null 2>&1) || (cd "$base/fetch" && apt-get source lammps)
  mv "$base/fetch"/lammps-*/ "$base/src" && rm -rf "$base/fetch"
fi

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
for t in "${targets[@]}"; do
  flags="-O3 -march=$t -DNDEBUG"
  dir=$base/$t
  stamp="lammps $version; CXXFLAGS $flags; $(c++ --version | head -1); MPI GRANULAR static"
  if [[ -x $dir/lmp && -f $dir/stamp && "$(cat "$dir/stamp")" == "$stamp" ]]; then
    echo "build_lammps: $dir/lmp up to date ($flags)"
    continue
  fi
  echo "build_lammps: building $dir/lmp ($flags); log $dir/build.log"
  rm -rf "$dir" && mkdir -p "$dir"
  start=$SECONDS
  if ! { cmake -S "$base/src/cmake" -B "$dir/build" -DCMAKE_BUILD_TYPE=Release \
           -DCMAKE_CXX_FLAGS_RELEASE="$flags" "${launcher[@]}" -DBUILD_SHARED_LIBS=OFF -DBUILD_MPI=ON \
           -DBUILD_OMP=OFF -DPKG_GRANULAR=ON -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_GZIP=OFF \
           -DWITH_FFMPEG=OFF -DBUILD_TOOLS=OFF &&
         nice -n 5 cmake --build "$dir/build" -j2; } >"$dir/build.log" 2>&1; then
    tail -20 "$dir/build.log" >&2
    echo "build_lammps: build failed; see $dir/build.log" >&2
    exit 1
  fi
  cp "$dir/build/lmp" "$dir/lmp"
  echo "$stamp" >"$dir/stamp"
  echo "build_lammps: $dir/lmp built in $((SECONDS - start)) s"
done
