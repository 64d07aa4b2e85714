#!/usr/bin/env bash
# make test: the Check runner (unit, command-line and physics checks).
# The last line printed is the runner's summary "N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."
export CK_DEFAULT_TIMEOUT=${CK_DEFAULT_TIMEOUT:-600}
log=$(mktemp)
t0=$(date +%s)
"${SD_RUN_TESTS:-./bin/run_tests}" | tee "$log"
rc=${PIPESTATUS[0]}
echo "(tests took $(( $(date +%s) - t0 )) s; MEASURED lines above carry the numbers)"
tail -n 1 "$log"
rm -f "$log"
exit "$rc"
