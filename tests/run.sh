#!/usr/bin/env bash
# make test: the Check runner (unit, CLI and physics checks). Its last line is "N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."
export CK_DEFAULT_TIMEOUT=${CK_DEFAULT_TIMEOUT:-600}
t0=$(date +%s)
./bin/run_tests
rc=$?
echo "tests took $(( $(date +%s) - t0 )) s"
exit $rc
