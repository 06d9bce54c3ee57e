# SPDX-License-Identifier: MIT
# Sourced by the job scripts (run.sbatch, campaign.sbatch): SLURM's time format in seconds.

to_seconds() {  # SLURM time ([D-]HH:MM:SS, MM:SS, ...) -> seconds; nothing for UNLIMITED
  local t=$1 d=0 h=0 m=0 s=0
  [[ "$t" =~ ^[0-9] ]] || return
  [[ "$t" == *-* ]] && { d=${t%%-*}; t=${t#*-}; }
  IFS=: read -r -a parts <<<"$t"
  case ${#parts[@]} in
    3) h=${parts[0]} m=${parts[1]} s=${parts[2]} ;;
    2) m=${parts[0]} s=${parts[1]} ;;
    1) m=${parts[0]} ;;
  esac
  echo $((10#$d * 86400 + 10#$h * 3600 + 10#$m * 60 + 10#$s))
}
