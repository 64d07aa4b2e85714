#!/usr/bin/env bash
# make test: the Check runner (unit, command-line and physics checks).
# The last line printed is the summary "tests: N passed, N failed" (the Check runner and tests/paper-check.sh).
set -uo pipefail
cd "$(dirname "$0")/.."
export CK_DEFAULT_TIMEOUT=${CK_DEFAULT_TIMEOUT:-600}
log=$(mktemp)
t0=$(date +%s)
"${SD_RUN_TESTS:-./bin/run_tests}" | tee "$log"
rc=${PIPESTATUS[0]}
echo "(tests took $(( $(date +%s) - t0 )) s; MEASURED lines above carry the numbers)"
summary=$(tail -n 1 "$log")
# the report check (tests/paper-check.sh): make QUALITY=draft paper, counted into the summary;
# SD_SKIP_PAPER=1 leaves it out
if [ "${SD_SKIP_PAPER:-0}" != 1 ]; then
  bash tests/paper-check.sh | tee "$log"
  prc=${PIPESTATUS[0]}
  [ "$prc" -eq 0 ] || rc=1
  pline=$(tail -n 1 "$log")
  np=$(sed -n 's/.* \([0-9]*\) passed, \([0-9]*\) failed.*/\1/p' <<< "$pline"); nf=$(sed -n 's/.* \([0-9]*\) passed, \([0-9]*\) failed.*/\2/p' <<< "$pline")
  cp=$(sed -n 's/.* \([0-9]*\) passed, \([0-9]*\) failed.*/\1/p' <<< "$summary"); cf=$(sed -n 's/.* \([0-9]*\) passed, \([0-9]*\) failed.*/\2/p' <<< "$summary")
  if [ -n "$np" ] && [ -n "$cp" ]; then
    summary="tests: $((cp + np)) passed, $((cf + nf)) failed"
  else
    rc=1; summary="tests: ${cp:-0} passed, $(( ${cf:-0} + ${nf:-0} + 1 )) failed (a runner printed no summary)"
  fi
fi
rm -f "$log"
echo "$summary"
exit "$rc"
