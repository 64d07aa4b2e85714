#!/usr/bin/env bash
# make test-clients: ParaView (pvbatch under a virtual X server) opens every XDMF descriptor given,
# steps through every time step and checks what it reads against the HDF5 file
# (tests/clients/paraview-check.py); one rendered frame per file lands in OUTDIR. Any line ParaView (or
# VTK, HDF5, X) prints that is not the check's own counts as a failure: a reader warning is one.
#   usage: tests/clients/paraview-check.sh OUTDIR FILE.xmf...
#   last line: "test-clients: N passed, M failed"
set -uo pipefail
out=$1; shift
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
log=$(mktemp "${TMPDIR:-/tmp}/sd_paraview_XXXXXX")
trap 'rm -f "$log"' EXIT
xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch "$here/paraview-check.py" "$out" "$@" > "$log" 2>&1
rc=$?
grep '^paraview-check: ' "$log" | grep -v ' passed, .* failed$'
# everything else ParaView said: each line a failure
noise=$(grep -v '^paraview-check: ' "$log" | grep -cv '^[[:space:]]*$')
if [ "$noise" -gt 0 ]; then
  echo "test-clients: ParaView printed $noise line(s) besides the checks (a reader error or warning):"
  grep -v '^paraview-check: ' "$log" | grep -v '^[[:space:]]*$' | sed 's/\x1b\[[0-9;]*m//g' | sort | uniq -c | sort -rn | head -20
fi
counts=$(sed -n 's/^paraview-check: \([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p' "$log" | tail -1)
if [ -z "$counts" ]; then
  echo "test-clients: pvbatch did not finish (exit $rc)"
  counts="0 1"
fi
read -r np nf <<< "$counts"
[ "$noise" -gt 0 ] && nf=$((nf + noise))
[ "$rc" -ne 0 ] && [ "$nf" -eq 0 ] && nf=1
echo "test-clients: $np passed, $nf failed"
[ "$nf" -eq 0 ]
