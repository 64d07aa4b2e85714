#!/usr/bin/env bash
# make paper: the macro file from the pipeline's outputs, then LaTeX in a build directory.
#   usage: paper/build.sh QUALITY "FIGS" OUT.pdf
# Fails (non-zero, OUT.pdf untouched) when a value, a reference, a citation or a figure is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 3 ]; then echo "usage: paper/build.sh QUALITY \"FIGS\" OUT.pdf" >&2; exit 2; fi
q=$1; figs=$2; out=$3
b=paper/build/$q
res=paper/$q/results.tex
mkdir -p "$b" "paper/$q"
trap 'rm -f "$res.tmp" "$out.tmp"' EXIT
bash paper/macros.sh "$q" "$figs" > "$res.tmp"
mv "$res.tmp" "$res"
rm -f "$b"/reproduction.{aux,toc,out,log,pdf}
log=$b/reproduction.log
for pass in 1 2 3; do
  if ! pdflatex -interaction=nonstopmode -halt-on-error -file-line-error -output-directory "$b" \
      -jobname reproduction "\\def\\sdresults{$res}\\input{paper/reproduction.tex}" > "$b/pass$pass.out" 2>&1; then
    echo "paper/build.sh: pdflatex failed (pass $pass); the end of $log:" >&2
    grep -n -A6 -E '^(!|.*:[0-9]+: )' "$log" | head -40 >&2 || tail -n 30 "$log" >&2
    exit 1
  fi
  # a third pass only when LaTeX asks for one (longtable widths, the table of contents)
  grep -q -E 'Rerun to get|Label\(s\) may have changed' "$log" || { [ $pass -ge 2 ] && break; }
done
if grep -n -E 'undefined|Undefined' "$log" >&2; then
  echo "paper/build.sh: undefined references or citations (above, from $log)" >&2
  exit 1
fi
for n in $figs; do
  f=figures/fig-$n/$q/fig-$n.pdf
  grep -q -F "$f" "$log" || { echo "paper/build.sh: $f was not included in the report" >&2; exit 1; }
done
over=$(grep -c '^Overfull' "$log" || true)
pages=$(sed -n 's/^Output written on .* (\([0-9]*\) pages.*/\1/p' "$log")
cp "$b/reproduction.pdf" "$out.tmp"
mv "$out.tmp" "$out"
echo "paper/build.sh: $out ($pages pages, $(echo $figs | wc -w) figures, $(grep -c '^\\sdset' "$res") values; $over overfull boxes)"
