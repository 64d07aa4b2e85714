#!/usr/bin/env bash
# make test, the report check: builds the reproduction report from draft-quality data
# (`make QUALITY=draft paper`, which makes the draft data first if it is missing: ~6 min on a fresh
# clone) and checks that every figure of the Makefile's FIGS is in it, that every value the report
# sources name is in the generated macro file, and that a name that is not there stops the build;
# then the pages before the appendix (at most 20) and what a referee reads (figure numbers, raw text, repository paths and doubled words in the
# prose, zeros that are no rounding residue, values printed as nan, paths outside the project, make
# variables in figures, figure fonts below 7 pt as printed, tables whose parts do not add up to their
# total, conclusions a holding row contradicts, comparison rows of unlike sides, verdicts that score
# no claim of the paper or say yes without a feature the paper describes), each check with a
# fixture it must catch.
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

# the report before its appendix has at most 20 pages: the page of the label sec:appendix (the
# first page of the appendix, which starts on a fresh page) from the .aux, confirmed in the PDF
# (that page of the built PDF carries the appendix's first heading)
maxpages=20
pagesbefore() {  # AUXFILE PDF: prints the number of pages before the appendix, or why it cannot
  local p t
  p=$(sed -n 's/^\\newlabel{sec:appendix}{{[^}]*}{\([0-9][0-9]*\)}{\([^}]*\)}.*/\1/p' "$1" | head -n 1)
  t=$(sed -n 's/^\\newlabel{sec:appendix}{{[^}]*}{\([0-9][0-9]*\)}{\([^}]*\)}.*/\2/p' "$1" | head -n 1)
  [ -n "$p" ] || { echo "no label sec:appendix in $1"; return 1; }
  pdftotext -f "$p" -l "$p" "$2" - 2> /dev/null | tr -s ' \n' '  ' | grep -q -F "$(echo "$t" | cut -d' ' -f1-3)" \
    || { echo "page $p of $2 does not carry the appendix heading \"$t\""; return 1; }
  echo $((p - 1))
}
if nb=$(pagesbefore paper/build/draft/reproduction.aux "$pdf"); then
  [ "$nb" -le "$maxpages" ] && ok "the report has $nb pages before its appendix (at most $maxpages)" \
    || bad "the report has $nb pages before its appendix, more than $maxpages"
else bad "could not measure the pages before the appendix: $nb"; fi
# fixture: a document of 21 pages before its appendix is caught, one of 20 passes
tp=$(mktemp -d)
for n in 21 20; do
  printf '%s\n' '\documentclass{article}\usepackage{hyperref}\begin{document}' "\\count1=0 \\loop\\ifnum\\count1<$n \\advance\\count1 by 1 page\\newpage\\repeat" \
    '\appendix\section{How each outcome is converged}\label{sec:appendix}x\end{document}' > "$tp/p$n.tex"
  (cd "$tp" && pdflatex -interaction=nonstopmode -halt-on-error "p$n.tex" > /dev/null 2>&1)
done
n21=$(pagesbefore "$tp/p21.aux" "$tp/p21.pdf"); n20=$(pagesbefore "$tp/p20.aux" "$tp/p20.pdf")
[ "$n21" = 21 ] && [ "$n20" = 20 ] && [ "$n21" -gt "$maxpages" ] && [ "$n20" -le "$maxpages" ] \
  && ok "a report of 21 pages before its appendix is caught, one of 20 passes (fixture: measured $n21 and $n20)" \
  || bad "the page-count check got the fixture wrong: ${n21:-none} and ${n20:-none}"
rm -rf "$tp"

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
# a value the text names only under \ifcsname sd@NAME\endcsname (written by its results script
# only where the run reaches it) may be undefined: the text has its other branch
guarded=$(cat paper/reproduction.tex paper/sections/*.tex | grep -o -E '\\ifcsname sd@[^\\]*\\endcsname' \
  | sed -E 's/\\ifcsname sd@(.*)\\endcsname/\1/' | sort -u)
undef=$(comm -23 <(echo "$names") <(echo "$defined") | comm -23 - <(echo "$guarded"))
n=$(echo "$names" | wc -l)
[ -z "$undef" ] && ok "all $n values named in paper/ are defined in $res, or named only under \\ifcsname" || bad "named in paper/ but not in $res: $(echo $undef)"
nov=$(grep -c '^Overfull' "$log")
[ "$nov" -eq 0 ] && ok "no overfull box in the report" || bad "$nov overfull boxes in $log: $(grep -m 3 '^Overfull' "$log" | tr '\n' ' ')"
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

# ---- the report as a referee reads it ----
# our figure N is numbered N: the label fig:N of every figure of FIGS carries the number N
fignum_bad() {  # AUXFILE FIGS: prints "fig:N is M" for every mismatch
  local aux=$1; shift
  for n in "$@"; do
    m=$(sed -n "s/^\\\\newlabel{fig:$n}{{\([^}]*\)}.*/\1/p" "$aux" | head -n 1)
    [ "$m" = "$n" ] || echo "fig:$n is ${m:-missing}"
  done
}
aux=paper/build/draft/reproduction.aux
bad_n=$(fignum_bad "$aux" $figs)
[ -z "$bad_n" ] && ok "our figure N is numbered N in the report ($(echo $figs | wc -w) figures)" || bad "figure numbers: $bad_n"
printf '%s\n' '\newlabel{fig:9}{{10}{12}{x}{figure.10}{}}' '\newlabel{fig:10}{{10}{13}{x}{figure.10}{}}' > "$tmp/bad.aux"
[ -n "$(fignum_bad "$tmp/bad.aux" 9 10)" ] && ok "a figure-number mismatch is caught (fixture: figure 9 numbered 10)" \
  || bad "the figure-number check passes a mismatch"

# no raw key, label, unit or repository path in the prose: the text of the report without its
# figures (graphicx draft mode), up to the software appendix (which lists the runs and files)
rawhits() {  # TEXTFILE: prints the offending lines
  grep -n -E '([[:alnum:]_.-]+/[[:alnum:]_.-]+\.(cfg|tsv|h5|sh|gp|dat|md|pdf)\b)|(\.(cfg|tsv|h5|md)\b)|(\b(mesh|material|frame|relax|stokes|swim|flow|sweep|critical|beads9|swelling)\.[a-zA-Z_]+)|(\b[A-Za-z]+_[A-Za-z0-9]+\b)|(\b(fig|tbl|eq|sec):[a-zA-Z])|(\bum\b)|(QUALITY=)' "$1"
}
mkdir -p "$tmp/txt"
for pp in 1 2 3; do
  pdflatex -interaction=nonstopmode -halt-on-error -output-directory "$tmp/txt" -jobname prose \
    "\\PassOptionsToPackage{draft}{graphicx}\\def\\sdresults{$res}\\input{paper/reproduction.tex}" > "$tmp/txt/out" 2>&1 || break
done
if [ -s "$tmp/txt/prose.pdf" ] && pdftotext "$tmp/txt/prose.pdf" "$tmp/txt/all.txt" 2> /dev/null; then
  cut=$(grep -n 'Software and the code behind every figure' "$tmp/txt/all.txt" | tail -n 1 | cut -d: -f1)
  # (graphicx's draft mode prints each figure's file name in its place: those lines are not prose)
  head -n "${cut:-999999}" "$tmp/txt/all.txt" | grep -v -E '^[[:space:][:cntrl:]]*figures/[^ ]+\.pdf[[:space:]]*$' > "$tmp/txt/prose.txt"
  hits=$(rawhits "$tmp/txt/prose.txt")
  [ -z "$hits" ] && ok "no raw key, label, unit or path in the prose ($(wc -l < "$tmp/txt/prose.txt") lines before the software appendix)" \
    || bad "raw keys or paths in the prose:$(echo "$hits" | head -n 8 | sed 's/^/\n    /')"
else
  bad "could not build or read the text-only report (pdflatex with graphicx draft, pdftotext)"
fi
printf '%s\n' 'the scene figures/fig-5/scene.cfg says' 'with swim.snap set' 'kappa from k_out' 'a speed in um/s' > "$tmp/raw.txt"
[ "$(rawhits "$tmp/raw.txt" | wc -l)" -eq 4 ] && ok "raw paths, scene keys, raw names and units are caught (fixture: 4 of 4 lines)" \
  || bad "the raw-text check misses a fixture line: $(rawhits "$tmp/raw.txt")"

# a value printed as zero to rounding is a rounding residue: a result or published value in the
# simulation's units or a pure number (its scale 1), never one in SI units (k_B T in J), a ratio or a
# derived number (paper/macros.sh: residue())
zerobad() {  # RESULTS.tex: prints the values wrongly printed as zero
  grep -o '^\\sdset{[^}]*}{\\ensuremath{0\\ (|\\cdot|<10^{-13})}}' "$1" | sed 's/^\\sdset{//; s/}{.*//' | while read -r name; do
    case $name in
      cmp/*/ours) continue ;;
      *ratio*|d/*|h5/*|cmp/*) echo "$name: not a quantity of its own"; continue ;;
      pub/*) u=$(awk -F'\t' -v k="${name#pub/}" '$1 == k {print $3}' data/published.tsv) ;;
      */*) u=$(awk -F'\t' -v k="${name#*/}" '$1 == k {print $3; exit}' "data/draft/${name%%/*}-results.tsv" 2> /dev/null) ;;
    esac
    echo "$u" | grep -q -E '(^|[^A-Za-z_])(J|m|mm|um|nm|s|ms|Pa|kPa|MPa|Hz|K|kg|N|W)([^A-Za-z_]|$)' && echo "$name: in $u"
    [ -z "$u" ] && echo "$name: no unit"
  done
}
zb=$(zerobad "$res")
[ -z "$zb" ] && ok "every value printed as zero to rounding is a residue of a quantity of scale 1 ($(grep -c '(|\\cdot|<10^{-13})' "$res") values)" \
  || bad "values printed as zero that are not rounding residues: $(echo $zb)"
printf '%s\n' '\sdset{pub/kT_room}{\ensuremath{0\ (|\cdot|<10^{-13})}}' '\sdset{d/t1_ratio_bead9_12}{\ensuremath{0\ (|\cdot|<10^{-13})}}' \
  '\sdset{fig-14/disk_12_force_total}{\ensuremath{0\ (|\cdot|<10^{-13})}}' > "$tmp/zero.tex"
[ "$(zerobad "$tmp/zero.tex" | wc -l)" -eq 2 ] && ok "k_B T in J and a ratio printed as zero are caught, a force residue is not (fixture)" \
  || bad "the zero check got the fixture wrong: $(zerobad "$tmp/zero.tex")"

# no path outside the project anywhere in the report (a reader has the project, not our machine)
extpath() { grep -n -E '(^|[[:space:](])(\.\./|/tmp/|/work/|/home/|/root/|/usr/)' "$1"; }
if pdftotext "$pdf" "$tmp/whole.txt" 2> /dev/null; then
  ep=$(extpath "$tmp/whole.txt")
  [ -z "$ep" ] && ok "no path outside the project in the report" || bad "paths outside the project:$(echo "$ep" | head -n 5 | sed 's/^/\n    /')"
else bad "pdftotext could not read $pdf"; fi
up=..  # the fixture's outside path is composed here, so that this file names none
printf '%s\n' "the full text used here is $up/reference/the-paper.tex" 'data/published.tsv holds them' > "$tmp/ep.txt"
[ "$(extpath "$tmp/ep.txt" | wc -l)" -eq 1 ] && ok "a path outside the project is caught (fixture)" || bad "the outside-path check got the fixture wrong"

# no value printed as nan or inf anywhere in the report (its figures and tables too)
nanhits() { grep -n -E '(^|[^[:alnum:]_])-?(nan|inf)([^[:alnum:]_]|$)' "$1"; }
if [ -s "$tmp/whole.txt" ]; then
  nh=$(nanhits "$tmp/whole.txt")
  [ -z "$nh" ] && ok "no value printed as nan or inf in the report" || bad "values printed as nan or inf:$(echo "$nh" | head -n 5 | sed 's/^/\n    /')"
else bad "no text of $pdf to look for nan in"; fi
printf '%s\n' 'from T = nan on' 'the rate is -nan' 'a NaN row stays empty; the infinite-period limit' > "$tmp/nan.txt"
[ "$(nanhits "$tmp/nan.txt" | wc -l)" -eq 2 ] && ok "a value printed as nan is caught, the word NaN is not (fixture)" || bad "the nan check got the fixture wrong: $(nanhits "$tmp/nan.txt")"

# no word doubled ("the the"), also across a line break: the text of the report without its figures
# (the text-only build above) before the software appendix, in its layout (pdftotext -layout), where
# table cells stand apart by more than one space
doubled() {  # LAYOUT.txt: prints each doubled word
  sed -E 's/^[[:space:]]+//; s/[[:space:]]+$//' "$1" | awk '{ printf "%s%s", (NR > 1 ? " " : ""), $0 } END { print "" }' \
    | grep -o -i -E '(^|[^[:alnum:]_-])([[:alpha:]]{2,}) \2([^[:alnum:]_-]|$)' | sed -E 's/^[^[:alpha:]]//; s/[^[:alpha:]]$//'
}
if [ -s "$tmp/txt/prose.pdf" ] && pdftotext -layout "$tmp/txt/prose.pdf" "$tmp/lay.txt" 2> /dev/null; then
  cut=$(grep -n 'Software and the code behind every figure' "$tmp/lay.txt" | tail -n 1 | cut -d: -f1)
  head -n "${cut:-999999}" "$tmp/lay.txt" > "$tmp/laymain.txt"
  dw=$(doubled "$tmp/laymain.txt")
  [ -z "$dw" ] && ok "no word doubled in the report before the software appendix" || bad "doubled words: $(echo "$dw" | sort | uniq -c | tr -s ' ' | paste -sd, -)"
else bad "could not read the text-only report in its layout"; fi
printf '%s\n' 'we fit the the exponent' 'and then a line ends with the' 'the next one starts with it' 'a table row:   yes    yes' 'the cycle and the thermal cycle' > "$tmp/dw.txt"
[ "$(doubled "$tmp/dw.txt" | paste -sd' ' -)" = "the the the the" ] && ok "a doubled word is caught, also across a line break; table cells apart and repeats apart are not (fixture: 2 of 2)" \
  || bad "the doubled-word check got the fixture wrong: $(doubled "$tmp/dw.txt" | paste -sd' ' -)"

# no repository path in the prose (a folder of the project followed by a name: the raw-text check
# above catches a file with its suffix, this one a folder or a file without)
repopath() { grep -n -E '(^|[^[:alnum:]_./-])(src|figures|data|paper|tests|docs|bin|build|env|\.ci)/[[:alnum:]_.-]' "$1"; }
if [ -s "$tmp/txt/prose.txt" ]; then
  rp=$(repopath "$tmp/txt/prose.txt")
  [ -z "$rp" ] && ok "no repository path in the prose" || bad "repository paths in the prose:$(echo "$rp" | head -n 5 | sed 's/^/\n    /')"
else bad "no prose text to look for repository paths in"; fi
printf '%s\n' 'the runs of figures/fig-10/ are' 'see src/fluid for the mobility' 'in the data and the figures' > "$tmp/rp.txt"
[ "$(repopath "$tmp/rp.txt" | wc -l)" -eq 2 ] && ok "a repository path in the prose is caught (fixture)" || bad "the repository-path check got the fixture wrong: $(repopath "$tmp/rp.txt")"

# a table whose last column is its net or total: in each row the printed parts add up to the printed
# total within their rounding (half a unit of each one's last digit), and that rounding is below a
# tenth of the total, so that the parts resolve it
sumbad() {  # RESULTS.tex TEX...: prints each row whose parts do not add up to its total
  local res=$1; shift
  awk '
    FNR == 1 { f++ }
    f == 1 && /^\\sdset\{/ { n = $0; sub(/^\\sdset\{/, "", n); t = n; sub(/\}.*/, "", n); sub(/^[^}]*\}\{/, "", t); sub(/\}$/, "", t); val[n] = t; next }
    f == 1 { next }
    /\\toprule/ { head = 1; sums = 0; next }
    head { if ($0 ~ /&[[:space:]]*(net|total)[[:space:]]*\\\\/) sums = 1; if ($0 ~ /\\midrule/) head = 0; next }
    /\\bottomrule/ { sums = 0; next }
    sums && /\\ours\{/ { row(FILENAME ":" FNR, $0) }
    # the value and half a unit of its last printed digit
    function num(t,   m, e, d) {
      gsub(/\\ensuremath\{|\}$/, "", t)
      if (t ~ /^0\\ \(\|\\cdot\|<10\^\{-13\}\)/) { H = 1e-13; return 0 }
      m = t; sub(/\\times.*/, "", m); e = 0
      if (t ~ /\\times10\^/) { e = t; sub(/.*\\times10\^\{?/, "", e); sub(/\}.*/, "", e) }
      d = 0; if (m ~ /\./) { d = m; sub(/.*\./, "", d); d = length(d) }
      H = 0.5 * 10 ^ (e - d); return (m + 0) * 10 ^ e }
    function row(where, s,   names, k, nm, v, sum, h, tot, ht) {
      k = 0
      while (match(s, /\\ours\{[^}]*\}/)) { names[++k] = substr(s, RSTART + 6, RLENGTH - 7); s = substr(s, RSTART + RLENGTH) }
      if (k < 2) return
      sum = 0; h = 0
      for (i = 1; i < k; i++) { if (!(names[i] in val)) return; sum += num(val[names[i]]); h += H }
      if (!(names[k] in val)) return
      tot = num(val[names[k]]); ht = H
      if ((sum - tot)^2 > (h + ht)^2) printf "%s: the parts add up to %.4g, the total is %.4g (rounding %.2g)\n", where, sum, tot, h + ht
      else if (h > 0.1 * (tot < 0 ? -tot : tot)) printf "%s: the parts are rounded to %.2g, more than a tenth of the total %.4g\n", where, h, tot }
  ' "$res" "$@"
}
sb=$(sumbad "$res" paper/sections/*.tex)
nst=$(cat paper/sections/*.tex | grep -c -E '&[[:space:]]*(net|total)[[:space:]]*\\\\')
[ -z "$sb" ] && ok "in the $nst table(s) with a net or total column, each row's parts add up to it within their rounding" || bad "tables whose parts do not add up:$(echo "$sb" | sed 's/^/\n    /')"
{ printf '%s\n' '\begin{tabular}{lrrrrrr}\toprule' 'released at & snap up & dome grows & dome deflates & snap down & flat & net\\\midrule'
  printf '%s\n' 'a & \ours{fig-10/dz_phase_snap_up} & \ours{fig-10/dz_phase_dome_up} & \ours{fig-10/dz_phase_dome_down} & \ours{fig-10/dz_phase_snap_down} & \ours{fig-10/dz_phase_flat} & \ours{fig-10/dz_com_cycle1}\\'
  printf '%s\n' 'b & \ours{d/fig10_phase_snap_up_uR} & \ours{d/fig10_phase_dome_up_uR} & \ours{d/fig10_phase_dome_down_uR} & \ours{d/fig10_phase_snap_down_uR} & \ours{d/fig10_phase_flat_uR} & \ours{d/fig10_phase_net_release_max_uR}\\'
  printf '%s\n' 'c & \ours{d/fig10_phase_snap_up_uR} & \ours{d/fig10_phase_dome_up_uR} & \ours{d/fig10_phase_dome_down_uR} & \ours{d/fig10_phase_snap_down_uR} & \ours{d/fig10_phase_flat_uR} & \ours{d/fig10_phase_net_uR}\\'
  printf '%s\n' '\bottomrule\end{tabular}'; } > "$tmp/sum.tex"
fsb=$(sumbad "$res" "$tmp/sum.tex")
[ "$(echo "$fsb" | grep -c -E 'sum.tex:(3|4):')" -eq 2 ] && [ "$(echo "$fsb" | grep -c .)" -eq 2 ] \
  && ok "a phase table rounded coarser than its net, and one whose net is not its parts' sum, are caught (fixture)" \
  || bad "the table-sum check got the fixture wrong: $fsb"

# no make variable in a figure: the text of every figure the draft report includes
makevar() { grep -n -E 'QUALITY=|\$\([A-Z_]+\)|\$\{[A-Z_]+\}' "$1"; }
mv_hits=""
nf=0
for fp in $(grep -o -E 'figures/[^ {}]+/draft/[^ {}]+\.pdf' "$log" | sort -u); do
  [ -s "$fp" ] || continue
  nf=$((nf + 1))
  pdftotext "$fp" "$tmp/fig.txt" 2> /dev/null && h=$(makevar "$tmp/fig.txt") && mv_hits="$mv_hits $fp: $h"
done
[ -z "$mv_hits" ] && ok "no make variable in the text of the $nf figures of the report" || bad "make variables in figures:$mv_hits"
printf '%s\n' 'Swimming framed disk (QUALITY=draft): where it snaps' 'Swimming framed disk (draft quality)' > "$tmp/mv.txt"
[ "$(makevar "$tmp/mv.txt" | wc -l)" -eq 1 ] && ok "a make variable in a figure title is caught (fixture)" || bad "the make-variable check got the fixture wrong"

# no font below 7 pt in a figure as the report prints it: the words of the report that its text-only
# build (graphicx draft: the same pages, each figure a framed box with its file name) does not have
# are the figures' words, at the scale the report includes them; a word's printed size is the
# thickness of its box over box_ratio (DejaVu Sans' ascent + descent: a pdfcairo word box is 1.163
# times its font size, calibrated on a figure drawn at a known 10 pt), its figure the nearest framed
# box on its page above the word's first caption below (else the nearest box). An enhanced-text sub- or superscript (0.8 of the word it touches) counts at the
# size of that word: 7 pt text with 5.6 pt indices passes, as LaTeX's 10 pt text has 7 pt ones.
box_ratio=1.163
figwords() {  # REPORT.pdf TEXTONLY.pdf: prints "FIGURE<TAB>POINTS<TAB>BASE<TAB>PAGE<TAB>WORD" per figure word
  local d; d=$(mktemp -d)
  pdftotext -tsv "$1" "$d/r.tsv" && pdftotext -tsv "$2" "$d/t.tsv" || { rm -rf "$d"; return 1; }
  awk -F'\t' -v OFS='\t' -v ratio="$box_ratio" '
    function nchar(s,  t) { t = s; gsub(/[\200-\277]/, "", t); return length(t) }
    FNR == 1 { f++ }
    f == 1 && $1 == 5 {
      inT[$2 SUBSEP $7 SUBSEP $8 SUBSEP $12] = 1
      if ($12 ~ /^figures\/.*\.pdf$/) { k = ++nfig[$2]; fname[$2, k] = $12; fy[$2, k] = $8 + $10 / 2 }
      # a caption starts its line with "Figure N:" (the word after "Figure" ends in a colon)
      if (pw == "Figure" && $6 == 1 && $12 ~ /^[0-9]+[a-z]?:$/) { c = ++ncap[$2]; capy[$2, c] = $8 }
      pw = ($6 == 0 ? $12 : ""); next }
    f == 2 && $1 == 4 { flush(); next }
    f == 2 && $1 == 5 { n++; P[n] = $2; L[n] = $7; T[n] = $8; W[n] = $9; H[n] = $10; X[n] = $12; next }
    # a line of rotated text has its words one above the other, and a word is then as thick as its
    # box is wide; a word alone on its line is rotated when its box is implausibly narrow or wide for
    # its characters as upright text (below 0.15 or above 1.1 em each)
    function flush(  i, h, v, vert, pu, k, best, bd, dd) {
      if (n == 0) return
      h = 0; v = 0
      for (i = 2; i <= n; i++) if ((T[i] - T[i-1])^2 > (L[i] - L[i-1])^2) v++; else h++
      if (n > 1) vert = (v > h)
      else { pu = W[1] / nchar(X[1]) / (H[1] / ratio); vert = (pu > 1.1 || pu < 0.15) }
      for (i = 1; i <= n; i++) {
        if ((P[i] SUBSEP L[i] SUBSEP T[i] SUBSEP X[i]) in inT || !(P[i] in nfig)) continue
        # its figure: the one whose caption is the first below the word (a figure stands above its
        # caption), else the nearest framed box
        best = ""; bd = 1e9
        for (k = 1; k <= nfig[P[i]]; k++) {
          ck = 1e9; for (c = 1; c <= ncap[P[i]]; c++) if (capy[P[i], c] > fy[P[i], k] && capy[P[i], c] < ck) ck = capy[P[i], c]
          if (ck < 1e9 && ck > T[i] && ck < bd) { bd = ck; best = fname[P[i], k] } }
        if (best == "") for (k = 1; k <= nfig[P[i]]; k++) { dd = (T[i] - fy[P[i], k])^2; if (dd < bd) { bd = dd; best = fname[P[i], k] } }
        m++; F[m] = best; Pg[m] = P[i]; Wd[m] = X[i]; V[m] = vert; S[m] = (vert ? W[i] : H[i]) / ratio
        x0[m] = L[i]; x1[m] = L[i] + W[i]; y0[m] = T[i]; y1[m] = T[i] + H[i]
      }
      n = 0 }
    function near(a, b) { return (a - b)^2 < 0.8^2 }
    function script(j, i) {  # j a sub- or superscript of i: 0.8 of its size, touching it along the text
      if (Pg[i] != Pg[j] || V[i] != V[j] || (S[j] - 0.8 * S[i])^2 > (0.04 * S[i])^2) return 0
      if (!V[j]) return (near(x0[j], x1[i]) || near(x1[j], x0[i])) && y0[j] < y1[i] && y1[j] > y0[i]
      return (near(y0[j], y1[i]) || near(y1[j], y0[i])) && x0[j] < x1[i] && x1[j] > x0[i] }
    END { flush()
      for (j = 1; j <= m; j++) {
        b = S[j]
        if (b < 7) for (i = 1; i <= m; i++) if (i != j && script(j, i)) { b = S[i]; break }
        print F[j], sprintf("%.2f", S[j]), sprintf("%.2f", b), Pg[j], Wd[j] } }
  ' "$d/t.tsv" "$d/r.tsv"
  rm -rf "$d"
}
smallfonts() {  # FIGWORDS: "FIGURE: P pt (WORD, page N)" for each figure whose smallest text is below 7 pt
  sort -t$'\t' -k1,1 -k3,3g "$1" | awk -F'\t' '!($1 in s) { s[$1] = 1; if ($3 < 6.95) printf "%s: %.1f pt (\"%s\", page %s)\n", $1, $3, $5, $4 }'
}
fontsum() {  # FIGWORDS: "N figures, smallest text P pt (FIGURE)"
  awk -F'\t' '!($1 in s) { s[$1] = 1; n++ } m == "" || $3 < m { m = $3; f = $1 } END { printf "%d figures, the smallest text %.1f pt (%s)", n, m, f }' "$1"
}
if [ -s "$tmp/txt/prose.pdf" ] && figwords "$pdf" "$tmp/txt/prose.pdf" > "$tmp/fw.tsv" && [ -s "$tmp/fw.tsv" ]; then
  # (the two builds must share their pages: nearly every word of the text-only build is in the report)
  nt=$(pdftotext -tsv "$tmp/txt/prose.pdf" - | awk -F'\t' '$1 == 5 && $12 !~ /^figures\//' | wc -l)
  nfw=$(cut -f 1 "$tmp/fw.tsv" | sort -u | wc -l)
  nin=$(grep -o -E 'figures/[^ {}<>]+\.pdf' "$log" | sort -u | wc -l)
  sf=$(smallfonts "$tmp/fw.tsv")
  if [ "$nfw" -ne "$nin" ]; then bad "the font check found the words of $nfw of the $nin included figures"
  elif [ -z "$sf" ]; then ok "no figure font below 7 pt as the report prints it ($(fontsum "$tmp/fw.tsv"); $nt words of text besides)"
  else bad "figure fonts below 7 pt as printed:$(echo "$sf" | sed 's/^/\n    /')"; fi
else bad "could not read the figures' words from $pdf and its text-only build"; fi
# fixture: a figure that declares 7 pt but is included at 5/7 of its width (printed at 5 pt) fails;
# one drawn at 8 pt and included at its own width passes, measured at 8 pt
mkdir -p "$tmp/ff/figures"
for spec in "small 7" "true 8"; do
  set -- $spec
  gnuplot -e "set terminal pdfcairo enhanced size 10cm,6cm font 'DejaVu Sans,$2' fontscale 0.75; set output '$tmp/ff/figures/$1.pdf'; \
    set xlabel 'swelling factor α'; set ylabel 'z_{CoM} / R'; set title 'Where it snaps'; plot sin(x) title 'the sine'" 2> /dev/null
done
printf '%s\n' '\documentclass{article}\usepackage[margin=2cm]{geometry}\usepackage{graphicx}\begin{document}' \
  'Two figures.\par\includegraphics[width=71.43mm]{figures/small.pdf}\par\includegraphics{figures/true.pdf}\end{document}' > "$tmp/ff/f.tex"
(cd "$tmp/ff" && pdflatex -interaction=nonstopmode -halt-on-error f.tex > /dev/null 2>&1 \
  && pdflatex -interaction=nonstopmode -halt-on-error -jobname t '\PassOptionsToPackage{draft}{graphicx}\input{f.tex}' > /dev/null 2>&1)
if figwords "$tmp/ff/f.pdf" "$tmp/ff/t.pdf" > "$tmp/ff/fw.tsv" 2> /dev/null; then
  fsf=$(smallfonts "$tmp/ff/fw.tsv")
  t8=$(awk -F'\t' '$1 ~ /true/ && (m == "" || $3 < m) { m = $3 } END { print m }' "$tmp/ff/fw.tsv")
  s5=$(awk -F'\t' '$1 ~ /small/ && (m == "" || $3 < m) { m = $3 } END { print m }' "$tmp/ff/fw.tsv")
  if echo "$fsf" | grep -q 'small.pdf' && ! echo "$fsf" | grep -q 'true.pdf' && awk -v a="$t8" -v b="$s5" 'BEGIN { exit !(a > 7.9 && a < 8.1 && b > 4.9 && b < 5.1) }'; then
    ok "a figure declaring 7 pt that prints at 5 pt is caught, one at a true 8 pt passes (fixture: measured $s5 and $t8 pt)"
  else bad "the font check got the fixture wrong (7 pt at 5/7 of its width: ${s5:-none} pt; 8 pt: ${t8:-none} pt): $fsf"; fi
else bad "could not build or read the font fixture"; fi
# fixture: two figures stacked on one page, a short one at a true 8 pt above a tall one printed at
# 5 pt whose title stands nearer the short one's centre than its own: the words go to the figure
# above their caption, so the tall one is caught and the short one is not
mkdir -p "$tmp/fs/figures"
gnuplot -e "set terminal pdfcairo enhanced size 12cm,3cm font 'DejaVu Sans,8' fontscale 0.75; set output '$tmp/fs/figures/short.pdf'; \
  set xlabel 'swelling factor'; plot sin(x) title 'short'" 2> /dev/null
gnuplot -e "set terminal pdfcairo enhanced size 12cm,14cm font 'DejaVu Sans,5' fontscale 0.75; set output '$tmp/fs/figures/tall.pdf'; \
  set title 'Where the tall one snaps'; set xlabel 'swelling factor'; plot cos(x) title 'tall'" 2> /dev/null
printf '%s\n' '\documentclass{article}\usepackage[margin=2cm]{geometry}\usepackage{graphicx}\begin{document}' \
  '\noindent\includegraphics{figures/short.pdf}\par Figure 1: Short.\par\medskip' \
  '\noindent\includegraphics{figures/tall.pdf}\par Figure 2: Tall.\end{document}' > "$tmp/fs/f.tex"
(cd "$tmp/fs" && pdflatex -interaction=nonstopmode -halt-on-error f.tex > /dev/null 2>&1 \
  && pdflatex -interaction=nonstopmode -halt-on-error -jobname t '\PassOptionsToPackage{draft}{graphicx}\input{f.tex}' > /dev/null 2>&1)
if figwords "$tmp/fs/f.pdf" "$tmp/fs/t.pdf" > "$tmp/fs/fw.tsv" 2> /dev/null && [ -s "$tmp/fs/fw.tsv" ]; then
  ssf=$(smallfonts "$tmp/fs/fw.tsv")
  tt=$(awk -F'\t' '$5 == "tall" || $5 == "Where" {print $1}' "$tmp/fs/fw.tsv" | sort -u | paste -sd' ' -)
  if echo "$ssf" | grep -q 'tall.pdf' && ! echo "$ssf" | grep -q 'short.pdf' && [ "$tt" = "figures/tall.pdf" ]; then
    ok "stacked figures: the tall one's title counts for it, not for the short one above (fixture: only the 5 pt figure caught)"
  else bad "the font check assigned the stacked figures' words wrongly (title and key of the tall one in: ${tt:-none}): $ssf"; fi
else bad "could not build or read the stacked-figure font fixture"; fi

# every comparison row: both sides in the same unit and both per cycle or both in total; every
# outcome row states whether it is converged (paper/draft/compare-rows.tsv, written by macros.sh)
rowbad() {  # ROWS.tsv: prints the faulty rows
  awk -F'\t' 'NR > 1 {
    if ($4 != $7) printf "%s: unit %s against %s\n", $1, $4, $7
    if ($5 != $8) printf "%s: %s against %s\n", $1, $5, $8
    if ($2 == "outcome" && ($9 == "" || $9 == "-")) printf "%s: an outcome without a convergence statement\n", $1
    if ($2 == "outcome" && ($10 == "" || $10 == "-")) printf "%s: an outcome without its section\n", $1
  }' "$1"
}
rows=paper/draft/compare-rows.tsv
if [ -s "$rows" ]; then
  rb=$(rowbad "$rows")
  [ -z "$rb" ] && ok "all $(($(wc -l < "$rows") - 1)) comparison rows compare like with like (unit, per cycle or total); every outcome row has its section and convergence" \
    || bad "comparison rows: $rb"
else bad "$rows missing"; fi
# no conclusion that a comparison contradicts: a sentence saying that no reading gives the published
# distance while a comparison row of such a reading holds (the claims and their rows below)
claimbad() {  # PROSE.txt ROWS.tsv: prints each claim the rows contradict
  local prose=$1 rows=$2
  while IFS='|' read -r phrase keys; do
    tr '\n' ' ' < "$prose" | tr -s ' ' | grep -q -i -F "$phrase" || continue
    for k in $keys; do
      awk -F'\t' -v k="$k" '$1 == k && $11 == 1 {f = 1} END {exit !f}' "$rows" && echo "\"$phrase\" while $k holds"
    done
  done <<'CLAIMS'
not found a protocol that gives the published distance|fig10_dzcycle fig10_dzcycle_max fig10_dzcycle_paper
no reading gives the published distance|fig10_dzcycle fig10_dzcycle_max fig10_dzcycle_paper
does not reproduce the published distance|fig10_dzcycle fig10_dzcycle_max fig10_dzcycle_paper
CLAIMS
}
if [ -s "$rows" ] && [ -s "$tmp/txt/prose.txt" ]; then
  cb=$(claimbad "$tmp/txt/prose.txt" "$rows")
  [ -z "$cb" ] && ok "no conclusion in the prose contradicts a comparison row that holds" || bad "conclusions against their rows: $cb"
else bad "no prose or comparison rows to check the conclusions against"; fi
printf 'We have not found a protocol that gives the published\ndistance; the paper does not say.\n' > "$tmp/claim.txt"
printf 'key\tclass\tours\tou\tob\tpub\tpu\tpb\tconv\tsec\tok\nfig10_dzcycle_max\toutcome\td/x\tR\tper cycle\td/y\tR\tper cycle\tc\tsec:fig10\t1\n' > "$tmp/claimrows.tsv"
[ -n "$(claimbad "$tmp/claim.txt" "$tmp/claimrows.tsv")" ] && ok "a conclusion contradicted by a holding row is caught (fixture)" || bad "the conclusion check passes a contradicted claim"

# a faulty compare table (a headline row of our per-cycle distance against the published
# distance after all cycles, and an outcome row without a convergence statement) is caught
{ head -n 1 <(grep '^key' paper/compare.tsv)
  printf 'old_dz_all\tfig-10/dz_com_per_cycle\tfig10_dz_com_all_cycles_abs\trel\t0.25\toutcome\tsec:fig10\t-\tconverged\t-\tfig 10\n'
  printf 'old_units\tfig-13/dz_com_per_cycle\ttable1_gamma_bead9_23\trel\t0.25\toutcome\tsec:fig13\t-\tconverged\t-\tunits\n'
  printf 'no_conv\tfig-11/prefactor_c\tfig11_prefactor_c\trel\t0.25\toutcome\tsec:fig11\t-\t-\t-\tfig 11\n'
} > "$tmp/cmp.tsv"
printf "what\tdecided by\tcause\tsection\n" > "$tmp/sum.tsv"
if SD_COMPARE="$tmp/cmp.tsv" SD_SUMMARY="$tmp/sum.tsv" SD_ROWS_OUT="$tmp/rows.tsv" SD_VERDICTS_OUT="$tmp/verd0.tsv" bash paper/macros.sh draft "$figs" > /dev/null 2> "$tmp/m.err"; then
  rb=$(rowbad "$tmp/rows.tsv")
  echo "$rb" | grep -q '^old_dz_all: per cycle against total' && echo "$rb" | grep -q '^old_units: unit R against 1' \
    && echo "$rb" | grep -q '^no_conv: an outcome without a convergence' \
    && ok "a per-cycle/total mix, a unit mismatch and a missing convergence statement are caught (fixture rows)" \
    || bad "the comparison-row check missed a fixture row: $rb"
else bad "paper/macros.sh failed on the fixture compare table: $(cat "$tmp/m.err")"; fi

# the verdicts of the summary: each scores a claim the paper makes (names its place in the paper),
# and "yes" only for a reading that shows every feature the paper describes for it (the rule of
# paper/macros.sh, printed in the report)
verdictbad() {  # VERDICTS.tsv: prints each faulty verdict row
  awk -F'\t' 'NR > 1 {
    if ($3 != "illustration" && ($2 == "" || $2 == "-" || tolower($2) ~ /^(none|not claimed)$/)) printf "%s: a verdict that names no claim of the paper\n", $1
    if ($3 == "yes" && $6 < $7) printf "%s: yes without a feature the paper describes (%d of %d)\n", $1, $6, $7
  }' "$1"
}
verd=paper/draft/verdict-rows.tsv
if [ -s "$verd" ]; then
  vb=$(verdictbad "$verd")
  [ -z "$vb" ] && ok "all $(($(wc -l < "$verd") - 1)) verdicts name the paper's claim they score; none is yes without a feature the paper describes" \
    || bad "verdicts: $vb"
else bad "$verd missing"; fi
{ printf 'what\tclaim\tverdict\tdeciding_held\tdeciding\tfeatures_held\tfeatures\n'
  printf 'Fig. 5: genuine hysteresis of the free disk\tnone\tno\t0\t1\t0\t0\n'
  printf 'Fig. 10: released at alpha_max\tSec. 4.3, fig. 10\tyes\t1\t1\t0\t2\n'
} > "$tmp/verd.tsv"
[ "$(verdictbad "$tmp/verd.tsv" | wc -l)" -eq 2 ] \
  && ok "a claim the paper does not make scored no, and a reading without the paper's growth phase scored yes, are caught (fixture rows)" \
  || bad "the verdict check got the fixture wrong: $(verdictbad "$tmp/verd.tsv")"
# the same two through paper/macros.sh: a summary row that names no claim of the paper is refused;
# a holding row whose reading lacks the growth phase is scored upper bound, not yes
hs=$(printf 'what\tdecided by\tfeatures\tclaim\tcause\tsection')
printf '%s\nFig. 5: genuine hysteresis of the free disk\td/fig5_genuine\t-\t-\tx\tsec:fig5\n' "$hs" > "$tmp/sumc.tsv"
if SD_SUMMARY="$tmp/sumc.tsv" SD_ROWS_OUT="$tmp/rowsc.tsv" SD_VERDICTS_OUT="$tmp/verdc.tsv" bash paper/macros.sh draft "$figs" > /dev/null 2> "$tmp/mc.err"; then
  bad "paper/macros.sh scores a summary row that names no claim of the paper (fixture)"
else grep -q 'names no claim of the paper' "$tmp/mc.err" && ok "paper/macros.sh refuses a summary row that names no claim of the paper (fixture)" \
  || bad "paper/macros.sh failed on the claim fixture for another reason: $(head -c 300 "$tmp/mc.err")"; fi
printf '%s\nFig. 10: released at alpha_max\tfig10_perm\td/fig10_growth_release_max\tSec. 4.3, fig. 10\tx\tsec:fig10\n' "$hs" > "$tmp/sumg.tsv"
if SD_SUMMARY="$tmp/sumg.tsv" SD_ROWS_OUT="$tmp/rowsg.tsv" SD_VERDICTS_OUT="$tmp/verdg.tsv" bash paper/macros.sh draft "$figs" > /dev/null 2> "$tmp/mg.err"; then
  vg=$(awk -F'\t' 'NR == 2 {print $3 " (rows " $4 " of " $5 ", features " $6 " of " $7 ")"}' "$tmp/verdg.tsv")
  case "$vg" in "upper bound (rows 1 of 1, features 0 of 1)") ok "a holding reading without the paper's growth phase is scored upper bound, not yes (fixture)";;
    *) bad "the verdict rule scored a reading without the growth phase: ${vg:-nothing}";; esac
else bad "paper/macros.sh failed on the growth-phase fixture: $(head -c 300 "$tmp/mg.err")"; fi
rm -rf "$tmp"
finish
