#!/usr/bin/env bash
# make test, the report check: builds the reproduction report from draft-quality data
# (`make QUALITY=draft paper`, which makes the draft data first if it is missing: ~6 min on a fresh
# clone) and checks that every figure of the Makefile's FIGS is in it, that every value the report
# sources name is in the generated macro file, and that a name that is not there stops the build.
# Prints one "ok"/"FAIL" line per check and last "paper checks: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."
pass=0; fail=0
ok() { echo "paper-check ok: $*"; pass=$((pass + 1)); }
bad() { echo "paper-check FAIL: $*"; fail=$((fail + 1)); }
finish() { echo "paper checks: $pass passed, $fail failed"; exit $(( fail > 0 )); }

pdf=paper/reproduction-draft.pdf
res=paper/draft/results.tex
log=paper/build/draft/reproduction.log
out=$(mktemp)
t0=$(date +%s)
# (a clean sub-make: variables of the calling make, e.g. SAN=1 or QUALITY=paper, do not leak in)
if env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL nice -n 10 ${MAKE:-make} --no-print-directory QUALITY=draft paper > "$out" 2>&1; then
  ok "make QUALITY=draft paper ($(( $(date +%s) - t0 )) s): $(grep '^paper/build.sh:' "$out" | tail -n 1)"
else
  bad "make QUALITY=draft paper failed; its last lines:"; tail -n 25 "$out" | sed 's/^/    /'
  rm -f "$out"; finish
fi
rm -f "$out"
[ -s "$pdf" ] && head -c 5 "$pdf" | grep -q '%PDF-' && ok "$pdf is a PDF" || bad "$pdf missing or not a PDF"

# every figure of FIGS is in the report
figs=$(sed -n 's/^FIGS := //p' Makefile)
missing=""
for n in $figs; do grep -q -F "figures/fig-$n/draft/fig-$n.pdf" "$log" || missing="$missing $n"; done
[ -z "$missing" ] && ok "all $(echo $figs | wc -w) figures of FIGS ($figs) are in the report" || bad "figures not in the report:$missing"
grep -q -F "\\def\\sdfiglist{$(echo $figs | tr ' ' '\n' | sort -n | paste -sd, -)}" "$res" \
  && ok "the report's figure list is the Makefile's FIGS" || bad "the figure list in $res is not FIGS ($figs)"

# every value the sources name is defined in the macro file
names=$(cat paper/reproduction.tex paper/sections/*.tex \
  | grep -o -E '\\(ours|pub|cmprow)\{[^}]*\}|\\hf\{[^}]*\}\{[^}]*\}|\\runinfo\{[^}]*\}' \
  | sed -E 's/\\ours\{(.*)\}/\1/; s/\\pub\{(.*)\}/pub\/\1/; s/\\cmprow\{(.*)\}/cmp\/\1\/ours/; s/\\hf\{(.*)\}\{(.*)\}/h5\/\1\/\2/; s/\\runinfo\{(.*)\}/h5\/\1\/version/' \
  | grep -v '#' | sort -u)
defined=$(grep -o '^\\sdset{[^}]*}' "$res" | sed 's/^\\sdset{//; s/}$//' | sort -u)
undef=$(comm -23 <(echo "$names") <(echo "$defined"))
n=$(echo "$names" | wc -l)
[ -z "$undef" ] && ok "all $n values named in paper/ are defined in $res" || bad "named in paper/ but not in $res: $(echo $undef)"
grep -q -E 'undefined|Undefined' "$log" && bad "undefined references in $log" || ok "no undefined reference or citation in $log"

# a value that is not there stops LaTeX (and so the build); a defined one does not
tmp=$(mktemp -d)
doc() { printf '%s\n' '\documentclass{article}\usepackage{graphicx,booktabs,array,longtable}' \
  '\input{paper/preamble.tex}' "\\input{$res}" '\begin{document}' "$1" '\end{document}' > "$tmp/t.tex"
  pdflatex -interaction=nonstopmode -halt-on-error -output-directory "$tmp" "$tmp/t.tex" > "$tmp/t.out" 2>&1; }
if doc '\ours{fig-13/dz_com_per_cycle}'; then ok "a defined value typesets"; else bad "a defined value does not typeset"; fi
if doc '\ours{fig-13/no_such_value}'; then bad "an undefined value did not stop LaTeX"
elif grep -q "no value named .fig-13/no_such_value" "$tmp/t.log"; then ok "an undefined value stops LaTeX with its name"
else bad "an undefined value failed LaTeX without naming it"; fi
# a figure of FIGS that was not made stops the macro script, naming it
if bash paper/macros.sh draft "4 99" > "$tmp/r.tex" 2> "$tmp/r.err"; then bad "a missing figure (fig 99) did not stop paper/macros.sh"
elif grep -q "figures/fig-99/draft/fig-99.pdf is missing" "$tmp/r.err"; then ok "a missing figure stops paper/macros.sh with its name"
else bad "a missing figure failed paper/macros.sh without naming it: $(cat "$tmp/r.err")"; fi
rm -rf "$tmp"
finish
