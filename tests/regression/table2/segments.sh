# SPDX-License-Identifier: MIT
# Sourced by long_relax/long_relax.sh and en09/en09.sh: a chute run as a chain of segments, each a
# new run (run.initial = the previous segment's checkpoint, or FIRST; none: from the pour), each
# resumable by --restart; a segment stopped before its end (a signal: it checkpoints and exits 0)
# ends the chain there, so that no segment starts from an unfinished one.
#   run_segments BAGNOLD SCENE DIR COUNT FIRST -- --set ... (every segment's settings)
run_segments() {
  local bagnold=$1 scene=$2 dir=$3 count=$4 previous=$5
  shift 6
  local checkout state out i
  checkout=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
  mkdir -p "$dir"
  for i in $(seq -f %02g 1 "$count"); do
    out=$dir/seg$i
    local start=()
    [[ -n $previous ]] && start=(--set "run.initial=\"$previous\"")
    state=$("$bagnold" check "$scene" "$@" "${start[@]}" | /usr/bin/python3 "$checkout/cluster/slurm/run_state.py" "$out" | cut -d' ' -f1)
    case $state in
      done) ;;
      resumable) nice -n 5 "$bagnold" run "$scene" --out "$out" "$@" "${start[@]}" --restart "$out/checkpoint.h5" >> "$out.log" 2>&1 ;;
      new) nice -n 5 "$bagnold" run "$scene" --out "$out" "$@" "${start[@]}" >> "$out.log" 2>&1 ;;
      *) echo "$out: $state" >&2; return 1 ;;
    esac
    state=$("$bagnold" check "$scene" "$@" "${start[@]}" | /usr/bin/python3 "$checkout/cluster/slurm/run_state.py" "$out" | cut -d' ' -f1)
    [[ $state == done ]] || { echo "$out: $state, stopping here" >&2; return 0; }
    previous=$out/checkpoint.h5
  done
}
