#!/usr/bin/env bash
# The machine-independence check (make test): the draft runs of tests/regress/machine/runs.tsv, each under
# several OpenBLAS kernel families in turn (OPENBLAS_CORETYPE: Prescott, Haswell, SkylakeX; on a CPU
# without AVX-512F, Sandybridge stands in for SkylakeX), one thread each, and every result compared
# across the families within the per-quantity tolerances of tests/regress/machine/tolerances.tsv. A run
# passes when it succeeds under every family, each output records the family it ran on
# (blas_core), and each of its results agrees. For each tolerance row the largest spread met is
# printed (MEASURED lines), so the table's "measured" column can be checked against this machine.
# Usage: tests/regress/machine-check.sh [SNAPDISK]   (SD_MACHINE_KERNELS overrides the families,
# SD_MACHINE_RUNS a pattern of run tags, SD_MACHINE_JOBS the runs at once: default 2)
set -uo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-${SD_BIN:-bin/snapdisk}}
dir=$(mktemp -d "${TMPDIR:-/tmp}/sd_machine.XXXXXX")
trap 'rm -rf "$dir"' EXIT
kernels=()
for k in ${SD_MACHINE_KERNELS:-Prescott Haswell SkylakeX}; do
  if [ "$k" = SkylakeX ] && ! grep -qw avx512f /proc/cpuinfo; then
    echo "machine: this CPU has no AVX-512F, so the SkylakeX kernels cannot run here: Sandybridge in their place"
    k=Sandybridge
  fi
  kernels+=("$k")
done
[ ${#kernels[@]} -ge 2 ] || { echo "machine: need at least two kernel families"; echo "machine: 0 passed, 1 failed"; exit 1; }
runs=$(grep -v '^#' tests/regress/machine/runs.tsv | awk -F'\t' -v pat="${SD_MACHINE_RUNS:-.}" 'NF >= 2 && $1 ~ pat')
# every (kernel, run) as a job, SD_MACHINE_JOBS at a time
jobs=$dir/jobs
for k in "${kernels[@]}"; do
  mkdir -p "$dir/$k"
  while IFS=$'\t' read -r tag scene over; do printf '%s\t%s\t%s\t%s\n' "$k" "$tag" "$scene" "$over"; done <<< "$runs"
done > "$jobs"
export bin dir
t0=$(date +%s)
tr '\n' '\0' < "$jobs" | xargs -0 -P "${SD_MACHINE_JOBS:-2}" -n 1 bash -c '
  IFS=$'"'"'\t'"'"' read -r k tag scene over <<< "$1"
  # shellcheck disable=SC2086
  OPENBLAS_CORETYPE=$k OMP_NUM_THREADS=1 "$bin" run "$scene" -o "$dir/$k/$tag.h5" --quality draft --threads 1 --quiet $over 2> "$dir/$k/$tag.err"
  echo $? > "$dir/$k/$tag.rc"
  [ -f "$dir/$k/$tag.h5" ] || exit 0
  h5dump -a /blas_core "$dir/$k/$tag.h5" | awk -F\" '"'"'/\(0\)/ {print $2}'"'"' > "$dir/$k/$tag.core"
  # every numeric result at full precision: name value
  h5dump -m %.17g -g /results "$dir/$k/$tag.h5" | awk '"'"'/^ *DATASET "/ {match($0, /"[^"]*"/); n = substr($0, RSTART + 1, RLENGTH - 2); next}
    /^ *ATTRIBUTE/ {inattr = 1} /^ *DATA \{/ {getline; if (!inattr && $0 !~ /"/) {sub(/^ *\(0\): */, ""); print n, $0} inattr = 0}'"'"' > "$dir/$k/$tag.res"
' _
echo "(machine: ${#kernels[@]} kernel families x $(wc -l <<< "$runs") runs in $(( $(date +%s) - t0 )) s)"
pass=0; fail=0
tol=$(grep -v '^#' tests/regress/machine/tolerances.tsv)
while IFS=$'\t' read -r tag scene over; do
  bad=""
  for k in "${kernels[@]}"; do
    rc=$(cat "$dir/$k/$tag.rc" 2>/dev/null || echo none)
    if [ "$rc" != 0 ]; then bad="$bad; exit $rc under $k: $(tail -n 1 "$dir/$k/$tag.err" 2>/dev/null | cut -c1-240)"; continue; fi
    core=$(cat "$dir/$k/$tag.core" 2>/dev/null)
    [ "$core" = "$k" ] || bad="$bad; asked for the $k kernels, ran on '$core'"
  done
  if [ -z "$bad" ]; then
    # compare every result with the first family's
    out=$(for k in "${kernels[@]}"; do sed "s/^/$k /" "$dir/$k/$tag.res"; done | awk -v tag="$tag" -v ref="${kernels[0]}" -v tol="$tol" '
      function glob(p) { gsub(/\./, "\\.", p); gsub(/\*/, ".*", p); return "^" p "$" }
      BEGIN { nt = split(tol, rows, "\n"); for (i = 1; i <= nt; i++) { split(rows[i], f, "\t"); rp[i] = glob(f[1]); kp[i] = glob(f[2]); rt[i] = f[3]; at[i] = f[4] + 0; } }
      { v[$1, $2] = $3; key[$2] = 1; fam[$1] = 1 }
      END {
        for (q in key) {
          for (i = 1; i <= nt; i++) if (tag ~ rp[i] && q ~ kp[i]) break;
          if (i > nt || rt[i] == "skip") continue;
          if (!((ref, q) in v)) { printf "BAD %s: missing under %s\n", q, ref; continue }
          a = v[ref, q] + 0
          for (k in fam) {
            if (k == ref) continue;
            if (!((k, q) in v)) { printf "BAD %s: missing under %s\n", q, k; continue }
            b = v[k, q] + 0; d = a - b; if (d < 0) d = -d
            s = (a < 0 ? -a : a); t = (b < 0 ? -b : b); if (t > s) s = t
            lim = rt[i] * s + at[i]
            r = (s > 0 ? d / s : 0)
            if (d > lim) printf "BAD %s: %s under %s, %s under %s: |difference| %.3g (%.3g relative) > %.3g\n", q, v[ref, q], ref, v[k, q], k, d, r, lim
            printf "ROW %d %s %.6g %.6g\n", i, q, r, d
          }
        }
      }')
    bad=$(grep '^BAD' <<< "$out" | sed 's/^BAD /; /' | tr -d '\n')
    grep '^ROW' <<< "$out" | sed "s/^ROW \([0-9]*\) /\1 $tag:/" >> "$dir/rows"
  fi
  if [ -z "$bad" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "machine: FAILED $tag${bad}"; fi
done <<< "$runs"
# the largest spread met under each tolerance row (relative, and absolute)
if [ -f "$dir/rows" ]; then
  sort -k1,1n -k3,3gr "$dir/rows" | awk -v tol="$tol" 'BEGIN { nt = split(tol, rows, "\n") } !seen[$1]++ {
      split(rows[$1], f, "\t"); printf "MEASURED: machine: row \"%s %s\" (rtol %s, atol %s): largest spread %.3g relative, %.3g absolute, at %s\n", f[1], f[2], f[3], f[4], $3, $4, $2 }'
fi
echo "machine: $pass passed, $fail failed (kernel families ${kernels[*]})"
[ "$fail" -eq 0 ]
