#!/usr/bin/env bash
# make costs: the cost table of a `make all` of one quality, from the runs themselves.
# Usage: costs.sh [QUALITY [--into FILE]] (QUALITY default draft): the table as markdown on stdout, or
# with --into in FILE between its lines `<!-- costs QUALITY: begin -->` and `<!-- costs QUALITY: end -->`.
# The runs: every .h5 output that `make all` at QUALITY builds (its dependency graph from make's own
# database, `make -pn QUALITY=Q all`, walked from all), each with the root attribute wall_time_s its
# run recorded (data/QUALITY/*.h5, data/thermal/*.h5); a run not built yet is listed as missing.
# The map's cells are runs too: their records data/QUALITY/map/{kramers,rate}-*.tsv, timed by the
# record's wall_run (a cell that ends without output has no .h5).
# Grouped by figure: fig-N-*.h5 under fig-N, fig-thermal-*.h5 and data/thermal/ under fig-thermal,
# data/QUALITY/map/ under fig-map.
# The critical path: the chain of runs, each needing the one before it (directly or through the
# tables made between them), whose wall times sum highest; no number of cores finishes make all
# sooner. Under -j2: a list schedule of the runs on two job slots (a run starts once the runs it
# needs are done and a slot is free, the ready run heading the longest chain first), each run
# taking its recorded wall time, and beside it the bound max(critical path, sum / 2). The recorded
# times are those of the make that built the runs (with -j2 two runs share the two cores), so the
# schedule is an estimate of that make's run time, the set-up, the build and the tables excluded.
set -euo pipefail
cd "$(dirname "$0")/../.."
q=${1:-draft} into=
if [ $# -ge 2 ]; then [ "$2" = --into ] && [ $# -eq 3 ] || { echo "usage: tests/bench/costs.sh [QUALITY [--into FILE]]" >&2; exit 2; }; into=$3; fi
case $q in draft|paper) ;; *) echo "tests/bench/costs.sh: QUALITY must be draft or paper, not '$q'" >&2; exit 2 ;; esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# make's dependency graph: "target<TAB>prerequisite" per edge (order-only prerequisites too)
make --no-print-directory -pnrR QUALITY="$q" all 2> /dev/null > "$tmp/db" || true
awk '/^# Files/ {f = 1; next} /^# files hash-table stats/ {f = 0}
  f && /^[^#\t ][^=]*:([^=]|$)/ && !/^[^:]*:=/ {
    i = index($0, ":"); t = substr($0, 1, i - 1); d = substr($0, i + 1); sub(/^:/, "", d); gsub(/\|/, " ", d)
    nt = split(t, T, " "); nd = split(d, D, " ")
    for (a = 1; a <= nt; a++) { print T[a] "\t"; for (b = 1; b <= nd; b++) print T[a] "\t" D[b] }
  }' "$tmp/db" | sort -u > "$tmp/edges"
grep -q "^all	" "$tmp/edges" || { echo "tests/bench/costs.sh: make's database holds no target all" >&2; exit 1; }
# the runs reached from all, and their wall times
awk -F'\t' '$2 != "" {d[$1] = d[$1] " " $2} END {
    n = 1; st[1] = "all"; seen["all"] = 1
    while (n > 0) { t = st[n--]; k = split(d[t], D, " "); for (i = 1; i <= k; i++) if (!(D[i] in seen)) { seen[D[i]] = 1; st[++n] = D[i] } }
    for (t in seen) if (t ~ /\.h5$/ || t ~ /\/map\/(kramers|rate)-[^\/]*\.tsv$/) print t }' "$tmp/edges" | sort > "$tmp/runs"
while read -r f; do
  w=missing
  case $f in
    *.tsv) [ -f "$f" ] && w=$(awk -F'\t' '$1 == "wall_run" {print $2; exit}' "$f") ;;
    *) [ -f "$f" ] && w=$(h5dump -m %.6f -a /wall_time_s "$f" 2> /dev/null | awk '/\(0\)/ {print $2; exit}') ;;
  esac
  printf '%s\t%s\n' "$f" "${w:-missing}"
done < "$tmp/runs" > "$tmp/walls"
awk -F'\t' -v q="$q" '
FILENAME ~ /walls$/ { W[$1] = $2; run[$1] = 1; nr++; R[nr] = $1; next }
$2 != "" { d[$1] = d[$1] " " $2 }
function fig(f,   b) { b = f; sub(/.*\//, "", b); if (f ~ /^data\/thermal\//) return "fig-thermal"
  if (f ~ /^data\/[a-z]+\/map\//) return "fig-map"
  if (match(b, /^fig-(thermal|release|rate|[0-9]+)/)) return substr(b, 1, RLENGTH); return "other" }
function w(f) { return W[f] == "missing" ? 0 : W[f] + 0 }
# the runs a target needs nearest (through non-run intermediates): RD[t], space separated
function runs_of(t,   k, D, i, s) {
  if (t in RDdone) return RD[t]
  RDdone[t] = 1; s = ""; k = split(d[t], D, " ")
  for (i = 1; i <= k; i++) s = s " " (D[i] in run ? D[i] : runs_of(D[i]))
  RD[t] = s; return s
}
# the longest chain of runs ending with run r (its own time included), and the run before it there
function chain(r,   k, D, i, c, best) {
  if (r in CH) return CH[r]
  CH[r] = w(r); best = 0; PREV[r] = ""; k = split(runs_of(r), D, " ")
  for (i = 1; i <= k; i++) { c = chain(D[i]); if (c > best) { best = c; PREV[r] = D[i] } }
  CH[r] = w(r) + best; return CH[r]
}
END {
  tot = 0; miss = 0
  for (i = 1; i <= nr; i++) { f = R[i]; g = fig(f); G[g] += w(f); NG[g]++; tot += w(f); if (W[f] == "missing") miss++ }
  # the critical path
  cp = 0; last = ""
  for (i = 1; i <= nr; i++) { c = chain(R[i]); if (c > cp) { cp = c; last = R[i] } }
  np = 0; for (f = last; f != ""; f = PREV[f]) P[++np] = f
  # the runs that need each run (for the schedule), and the longest chain from each run on (its tail)
  for (i = 1; i <= nr; i++) { k = split(runs_of(R[i]), D, " "); NEED[R[i]] = 0
    for (j = 1; j <= k; j++) if (!((R[i], D[j]) in E)) { E[R[i], D[j]] = 1; NEED[R[i]]++; USERS[D[j]] = USERS[D[j]] " " R[i] } }
  for (pass = 1; pass <= nr; pass++) { ch = 0
    for (i = 1; i <= nr; i++) { f = R[i]; t = w(f); k = split(USERS[f], U, " "); m = 0; for (j = 1; j <= k; j++) if (TAIL[U[j]] > m) m = TAIL[U[j]]
      if (TAIL[f] != t + m) { TAIL[f] = t + m; ch = 1 } }
    if (!ch) break }
  # the list schedule on two slots
  now = 0; done = 0; busy = 0
  for (i = 1; i <= nr; i++) LEFT[R[i]] = NEED[R[i]]
  while (done < nr) {
    while (busy < 2) { best = ""; for (i = 1; i <= nr; i++) { f = R[i]; if (!(f in START) && LEFT[f] == 0 && (best == "" || TAIL[f] > TAIL[best])) best = f }
      if (best == "") break; START[best] = now; END_[best] = now + w(best); busy++ }
    nxt = -1; for (i = 1; i <= nr; i++) { f = R[i]; if ((f in START) && !(f in FIN) && (nxt < 0 || END_[f] < nxt)) nxt = END_[f] }
    now = nxt
    for (i = 1; i <= nr; i++) { f = R[i]; if ((f in START) && !(f in FIN) && END_[f] <= now) { FIN[f] = 1; done++; busy--; k = split(USERS[f], U, " "); for (j = 1; j <= k; j++) LEFT[U[j]]-- } }
  }
  bound = cp > tot / 2 ? cp : tot / 2
  printf "Runs of `make QUALITY=%s all`: %d, their wall times (`wall_time_s`) summing to %.0f s%s.\n\n", q, nr, tot, (miss ? sprintf(" (%d not built: counted as 0)", miss) : "")
  printf "| figure | runs | run time [s] | share |\n|---|---:|---:|---:|\n"
  ng = 0; for (g in G) GL[++ng] = g
  for (i = 1; i <= ng; i++) for (j = i + 1; j <= ng; j++) if (G[GL[j]] > G[GL[i]]) { t = GL[i]; GL[i] = GL[j]; GL[j] = t }
  for (i = 1; i <= ng; i++) printf "| %s | %d | %.1f | %.1f %% |\n", GL[i], NG[GL[i]], G[GL[i]], (tot > 0 ? 100 * G[GL[i]] / tot : 0)
  printf "| **all** | %d | %.1f | 100 %% |\n\n", nr, tot
  printf "Critical path (%.1f s, %.1f %% of the sum): ", cp, (tot > 0 ? 100 * cp / tot : 0)
  for (i = np; i >= 1; i--) { b = P[i]; printf "%s`%s` (%.1f s)", (i < np ? " -> " : ""), b, w(b) }
  printf ".\nUnder `-j2`: the list schedule of the runs on two slots ends after %.0f s (the bound max(critical path, sum / 2) = %.0f s).\n\n", now, bound
  for (i = 1; i <= ng; i++) {
    g = GL[i]; printf "<details><summary>%s: %d runs, %.1f s</summary>\n\n| run | run time [s] |\n|---|---:|\n", g, NG[g], G[g]
    n = 0; for (j = 1; j <= nr; j++) if (fig(R[j]) == g) L[++n] = R[j]
    for (a = 1; a <= n; a++) for (b = a + 1; b <= n; b++) if (w(L[b]) > w(L[a])) { t = L[a]; L[a] = L[b]; L[b] = t }
    for (a = 1; a <= n; a++) printf "| `%s` | %s |\n", L[a], (W[L[a]] == "missing" ? "missing" : sprintf("%.1f", w(L[a])))
    printf "\n</details>\n\n"
  }
}' "$tmp/walls" "$tmp/edges" > "$tmp/table.md"
if [ -z "$into" ]; then cat "$tmp/table.md"; exit 0; fi
b="<!-- costs $q: begin -->" e="<!-- costs $q: end -->"
[ "$(grep -cxF "$b" "$into")" = 1 ] && [ "$(grep -cxF "$e" "$into")" = 1 ] || { echo "tests/bench/costs.sh: $into lacks the lines '$b' and '$e'" >&2; exit 1; }
awk -v b="$b" -v e="$e" -v t="$tmp/table.md" '$0 == b {print; while ((getline l < t) > 0) print l; skip = 1; next} $0 == e {skip = 0} !skip' "$into" > "$tmp/into"
cat "$tmp/into" > "$into"
