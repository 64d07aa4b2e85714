#!/usr/bin/env bash
# make test: the Check runner (unit, command-line and physics checks), then the machine-independence
# check (tests/regress/machine-check.sh; SD_SKIP_MACHINE=1 leaves it out) and the report check
# (tests/paper-check.sh: make QUALITY=draft paper; SD_SKIP_PAPER=1 leaves it out), the check of make
# converge's extrapolation (tests/regress/converge-check.sh), the check that the repository stands on
# its own (tests/regress/selfcontained-check.sh: no reference outside it, every docs link resolves,
# docs/layout.md lists src/), the check of src/'s layers (tests/regress/layering-check.sh) and the
# check of the build's libraries (tests/regress/build-check.sh) and the check of the hydrogel disk's
# gamma_FvK (tests/regress/hydrogel-check.sh), and after the report the sweeps against the rates
# (tests/regress/sweep-check.sh) and fig-map's results against its map (tests/regress/map-check.sh;
# both left out with SD_SKIP_PAPER=1), each counted into the summary. The
# last line printed is that summary: "tests: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."
export CK_DEFAULT_TIMEOUT=${CK_DEFAULT_TIMEOUT:-600}
log=$(mktemp)
t0=$(date +%s)
"${SD_RUN_TESTS:-./bin/run_tests}" | tee "$log"
rc=${PIPESTATUS[0]}
echo "(tests took $(( $(date +%s) - t0 )) s; MEASURED lines above carry the numbers)"
counts() { sed -n 's/.* \([0-9]*\) passed, \([0-9]*\) failed.*/\1 \2/p' <<< "$1"; }
read -r np nf <<< "$(counts "$(tail -n 1 "$log")")"
[ -n "${np:-}" ] || { rc=1; np=0; nf=1; echo "(the Check runner printed no summary)"; }
# a further check script: its last line's counts join the summary
add() {
  bash "$@" | tee "$log"
  [ "${PIPESTATUS[0]}" -eq 0 ] || rc=1
  local p f
  read -r p f <<< "$(counts "$(tail -n 1 "$log")")"
  if [ -n "${p:-}" ]; then np=$((np + p)); nf=$((nf + f)); else rc=1; nf=$((nf + 1)); echo "($1 printed no summary)"; fi
}
[ "${SD_SKIP_MACHINE:-0}" = 1 ] || add tests/regress/machine-check.sh "${SD_BIN:-bin/snapdisk}"
add tests/regress/converge-check.sh
add tests/regress/selfcontained-check.sh
add tests/regress/layering-check.sh
add tests/regress/build-check.sh
add tests/regress/hydrogel-check.sh
[ "${SD_SKIP_PAPER:-0}" = 1 ] || add tests/paper-check.sh
[ "${SD_SKIP_PAPER:-0}" = 1 ] || add tests/regress/sweep-check.sh
[ "${SD_SKIP_PAPER:-0}" = 1 ] || add tests/regress/map-check.sh
rm -f "$log"
echo "tests: $np passed, $nf failed"
exit "$rc"
