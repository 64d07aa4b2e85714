#!/usr/bin/env bash
# One run of the designer's map (make map): fig 10's disk at one attraction depth and thickness.
# Usage: cell.sh STEM OUT.h5 OUT.tsv -- COMMAND...
#   STEM      e<EPS>-h<H>: frame.epsilon = EPS, the thickness h/R = H (a token P_Q reads P/Q: h1_3 is 1/3)
#   COMMAND   the snapdisk run command without -o (its scene and protocol keys); this script adds
#             -o OUT.h5, --set frame.epsilon=EPS and --set material.gamma_FvK (from h/R, gamma.sh)
# Writes OUT.tsv (key, value), whatever the run's end: the cell (epsilon, h_over_R, gamma_FvK), the
# run's status, its message (the last line it printed to stderr when it did not end ok) and wall time
# wall_run [s], then every line of `snapdisk results OUT.h5` when the run wrote it. Status:
#   ok           the run ended and wrote its results (results/outcome = ok)
#   no_band      the kramers protocol found no band (the branch born at alpha_c,f does not turn back:
#                a supercritical bifurcation); no OUT.h5
#   mesh_folded  a triangle collapsed during a snap (exit 3, results/outcome = mesh_folded)
#   failed       any other end; the message says why
# A run that does not end ok is recorded, not an error: the script exits 0 once OUT.tsv is written.
set -uo pipefail
stem=${1:?usage: cell.sh STEM OUT.h5 OUT.tsv -- COMMAND...}; h5=${2:?}; out=${3:?}; shift 3
[ "${1:-}" = -- ] || { echo "cell.sh: expected -- before the command" >&2; exit 2; }
shift
[[ $stem =~ ^e([0-9.eE+-]+)-h([0-9._]+)$ ]] || { echo "cell.sh: stem '$stem' is not e<EPS>-h<H>" >&2; exit 2; }
eps=${BASH_REMATCH[1]}; htok=${BASH_REMATCH[2]}
dir=$(dirname "$0")
h=$(bash "$dir/gamma.sh" h "$htok") && g=$(bash "$dir/gamma.sh" gamma "$htok") || exit 2
log=$out.log
rm -f "$h5" "$out.tmp"
echo "map cell $stem: epsilon = $eps, h/R = $h, gamma_FvK = $g: $* -o $h5" >&2
t0=$(date +%s.%N)
"$@" -o "$h5" --set frame.epsilon="$eps" --set material.gamma_FvK="$g" 2> "$log"
rc=$?
t1=$(date +%s.%N)
wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}')
msg=$(grep -v '^\s*$' "$log" | tail -n 1 | tr '\t' ' ')
status=failed
if [ -r "$h5" ]; then
  outcome=$(./bin/snapdisk results "$h5" 2>/dev/null | awk -F'\t' '$1 == "outcome" {print $2}')
  case $rc:$outcome in
    0:ok) status=ok; msg= ;;
    3:mesh_folded) status=mesh_folded; msg=$(./bin/snapdisk results "$h5" | awk -F'\t' '$1 == "outcome_message" {print $2}') ;;
  esac
elif [ $rc -ne 0 ] && grep -q 'there is no band' "$log"; then
  status=no_band
fi
{
  printf 'epsilon\t%s\n' "$eps"
  printf 'h_over_R\t%s\n' "$h"
  printf 'gamma_FvK\t%s\n' "$g"
  printf 'status\t%s\n' "$status"
  printf 'exit_code\t%s\n' "$rc"
  printf 'message\t%s\n' "$msg"
  printf 'wall_run\t%s\n' "$wall"
  if [ -r "$h5" ]; then
    printf 'alpha_max\t%s\n' "$(h5dump -m %.17g -a /swim.alpha_max "$h5" | awk '/\(0\)/ {print $2; exit}')"
    printf 'n_B\t%s\n' "$(h5dump -a /mesh.n_B "$h5" | awk '/\(0\)/ {print $2; exit}')"
    ./bin/snapdisk results "$h5" | cut -f1,2
  fi
} > "$out.tmp" && mv "$out.tmp" "$out"
echo "map cell $stem: $status ($wall s)${msg:+: $msg}" >&2
