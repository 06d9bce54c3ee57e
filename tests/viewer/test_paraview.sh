#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest viewer.paraview_xdmf: does a real viewer open what bagnold writes? Runs the default chute
# briefly with snapshots, then Debian's ParaView (pvbatch) opens DIR/snapshots.xmf with each of its
# XDMF readers, checks count and arrays against the HDF5 file and renders spheres coloured by
# velocity (open_snapshots.py).
#
#   tests/viewer/test_paraview.sh BAGNOLD INPUT_DIR WORK_DIR [PNG]   (PNG default WORK_DIR/default_chute.png)
#
# ParaView (~440 MB) is installed by cluster/install_deps.sh --viewer when missing. Where that cannot
# happen (not root and no password-less sudo, no network, apt fails) the test says why and exits 77,
# which CTest reports as skipped.
set -euo pipefail
bagnold=$1 input=$2 work=$3
png=${4:-$work/default_chute.png}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
skip() { echo "SKIP: $*"; exit 77; }

if ! dpkg-query -W -f='${Status}\n' paraview python3-paraview xvfb xauth 2>/dev/null |
     grep -c "install ok installed" | grep -qx 4; then
  [[ $(id -u) -eq 0 ]] || sudo -n true 2>/dev/null ||
    skip "ParaView is not installed and installing needs root: run cluster/install_deps.sh --viewer"
  start=$SECONDS
  "$here/../../cluster/install_deps.sh" --viewer >"$work.install.log" 2>&1 ||
    skip "installing ParaView failed (no network? see $work.install.log): $(tail -1 "$work.install.log")"
  echo "installed ParaView in $((SECONDS - start)) s"
fi

rm -rf "$work" && mkdir -p "$work"
# Three snapshots (steps 0, 500, 1000) of the default chute from its developed state: a time series.
"$bagnold" run "$input/default.toml" --out "$work/run" --set run.steps=1000 --set run.thermo_every=500 \
  --set output.snapshot_every=500 >"$work/run.log" 2>&1 || { cat "$work/run.log"; exit 1; }

# Debian's pvbatch renders through X (GLX): a virtual X server where there is no display.
env -u DISPLAY pvbatch "$here/open_snapshots.py" "$work/run"

# Debian's pvbatch renders through X (GLX): a virtual X server where there is no display. On the
# shared development VM a quarter to a half of all X connections to Xvfb fail in their setup
# (xcb_connect: XCB_CONN_ERROR, Xvfb logging nothing) and VTK then aborts with "bad X server
# connection": only that is tried again, up to 6 times.
display=()
for try in 1 2 3 4 5 6; do
  [[ -n ${DISPLAY:-} ]] || display=(xvfb-run -a -n $((100 + ($$ + try * 7) % 800)) -s "-screen 0 1024x1024x24")
  rc=0
  "${display[@]}" pvbatch "$here/open_snapshots.py" "$work/run" "$png" >"$work/pvbatch.log" 2>&1 || rc=$?
  ((rc != 0)) && grep -q "bad X server connection" "$work/pvbatch.log" && ((try < 6)) && continue
  break
done
grep -v '^\s*$' "$work/pvbatch.log" | head -40
((rc == 0)) || { echo "FAIL: pvbatch exited $rc"; exit 1; }
((try == 1)) || echo "rendered at try $try (X connection refused before)"
[[ -s $png ]] || { echo "FAIL: no picture at $png"; exit 1; }
echo "picture: $png ($(stat -c %s "$png") bytes)"
