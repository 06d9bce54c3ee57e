#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fuzzes the scene parser and the checkpoint reader with libFuzzer for a set time each (both at
# once, niced), starting from the seed corpus. Findings land in build/fuzz/findings/<target>/;
# turn each into a test by copying it to tests/fuzz/crashes/<target>/ once it is fixed.
#   tests/fuzz/run.sh [SECONDS]           default 1800 (what the hardening issue asks)
#   BAGNOLD_FUZZ_SEAL=1 tests/fuzz/run.sh  checkpoint inputs get a valid header (reach HDF5)
#   FUZZ_NICE=0 tests/fuzz/run.sh          not niced (default nice 19: it yields to other work)
#   FUZZ_FLAGS="-fork=1 -ignore_crashes=1" tests/fuzz/run.sh   go on after a finding
#   FUZZ_TARGETS=checkpoint tests/fuzz/run.sh   one target only
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-1800}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
work=build/fuzz/findings
mkdir -p "$work/scene" "$work/checkpoint" build/fuzz/corpus/scene build/fuzz/corpus/checkpoint
fuzz() {  # target, seed directories...
  local target=$1; shift
  nice -n "${FUZZ_NICE:-19}" "build/fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -artifact_prefix="$work/$target/" -print_final_stats=1 ${FUZZ_FLAGS:-} "build/fuzz/corpus/$target" "$@" \
    > "$work/$target.log" 2>&1
}
cp input/*.toml build/fuzz/corpus/scene/  # libFuzzer takes directories only
declare -A seeds=([scene]="input/table2 input/shear_box tests/data/bad_scenes tests/fuzz/crashes/scene"
                  [checkpoint]="tests/fuzz/corpus/checkpoint tests/fuzz/crashes/checkpoint")
targets=(${FUZZ_TARGETS:-scene checkpoint})
pids=()
for target in "${targets[@]}"; do
  # shellcheck disable=SC2086  # the seed list splits into directories
  fuzz "$target" ${seeds[$target]} &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
for target in "${targets[@]}"; do
  echo "== $target: $(grep -E '^stat::number_of_executed_units' "$work/$target.log" || true)"
  grep -E "^(==|SUMMARY|artifact_prefix|Test unit written)" "$work/$target.log" || true
done
exit $status
