#!/usr/bin/env bash
# make test-targets: every target of the table in docs/targets.md built at draft quality, one `make`
# each, in this tree (the draft data already there is reused). A target that is not a draft build
# is named below with the reason it is left out; a documented target that is neither built nor
# left out fails the check, so a new row in the table is a new check. The last line reads
# "targets: N passed, M failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
# left out: the checks themselves and what installs, benchmarks, fuzzes or runs for an hour
declare -A skip=(
  [test]="the checks themselves" ["test SAN=1"]="the checks themselves, sanitised" [test-targets]="this check"
  [test-clients]="installs ParaView (env/packages-clients.txt)" [test-cluster]="installs Slurm (env/packages-clients.txt)"
  [bench]="a benchmark (~6 min), rates not checks" [tradeoff]="a benchmark of the accuracy knobs"
  [tradeoff-swim]="a benchmark of up to 1.5 h" [fuzz]="a fuzzing campaign" [fuzz-h5]="a fuzzing campaign"
  [test-thermal]="a statistical check (600 trajectories, ~15 min), not a build"
  [clean]="removes the outputs the others need" [setup]="installs packages (part of every build)"
  ["golden REF=C"]="compares against another commit (tests/regress/golden-check.sh)"
  [all]="built at draft by tests/paper-check.sh (make QUALITY=draft paper) in make test"
)
mapfile -t targets < <(grep -o '^| `make [^`]*`' docs/targets.md | sed 's/^| `make //; s/`$//')
pass=0; fail=0; log=$(mktemp); trap 'rm -f "$log"' EXIT
for t in "${targets[@]}"; do
  if [ -n "${skip[$t]+x}" ]; then echo "targets: $t: left out (${skip[$t]})"; continue; fi
  t0=$(date +%s)
  # shellcheck disable=SC2086
  if make --no-print-directory -j"${SD_TARGETS_JOBS:-2}" QUALITY=draft $t > "$log" 2>&1; then
    pass=$((pass + 1)); echo "targets: make QUALITY=draft $t: built in $(( $(date +%s) - t0 )) s"
  else
    fail=$((fail + 1)); echo "targets: make QUALITY=draft $t FAILED: $(grep -v '^make' "$log" | tail -n 3 | tr '\n' ' ' | cut -c1-400)"
  fi
done
echo "targets: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
