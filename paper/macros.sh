#!/usr/bin/env bash
# The report's numbers: writes the LaTeX macro file that paper/reproduction.tex reads.
#   usage: paper/macros.sh QUALITY "FIGS" > paper/QUALITY/results.tex
# Nothing in the report is typed in: every value comes from this file, which is made from
#   data/QUALITY/*-results.tsv        our derived numbers (name, value, unit, words)
#   data/QUALITY/*.h5                 the root attributes of every run (scene parameters, version, ...)
#   data/QUALITY/fig-8-delta-table.tsv, fig-11-{disk,bead9}.tsv, data/bench.tsv,
#   data/tradeoff-swim*.tsv           tables (the optional ones show how to build them when absent)
#   data/published.tsv                the published values (the only hand-typed numbers)
#   paper/compare.tsv                 which of ours is compared with which published value, and how
#   the machine                       package versions (dpkg-query), compiler, git describe
# Each value becomes \sdset{NAME}{TEXT}; the report reads it with \ours{NAME}, which stops the
# build when NAME is not defined. Numbers are formatted here (printf), not in TeX.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 2 ]; then echo "usage: paper/macros.sh QUALITY \"FIGS\"" >&2; exit 2; fi
q=$1
figs=$(printf '%s\n' $2 | sort -n | tr '\n' ' ')
d=data/$q
[ -d "$d" ] || { echo "paper/macros.sh: $d does not exist (run make QUALITY=$q all first)" >&2; exit 1; }
for n in $figs; do
  f=figures/fig-$n/$q/fig-$n.pdf
  [ -s "$f" ] || { echo "paper/macros.sh: figure $f is missing (make QUALITY=$q fig-$n)" >&2; exit 1; }
  [ -s paper/sections/fig-$n.tex ] || { echo "paper/macros.sh: fig $n is in FIGS but paper/sections/fig-$n.tex does not exist" >&2; exit 1; }
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
vals=$tmp/values.tsv   # name <TAB> raw value (numbers as written by the pipeline, or words)
: > "$vals"

units=$tmp/units.tsv   # name <TAB> unit, for the comparison rows (our results and the published values)
: > "$units"
# our results: fig-10-results.tsv -> fig-10/NAME
for f in "$d"/*-results.tsv; do
  [ -e "$f" ] || continue
  p=$(basename "$f" -results.tsv)
  awk -F'\t' -v p="$p" '!/^#/ && NF >= 2 {print p "/" $1 "\t" $2}' "$f" >> "$vals"
  awk -F'\t' -v p="$p" '!/^#/ && NF >= 3 {print p "/" $1 "\t" $3}' "$f" >> "$units"
done
awk -F'\t' '!/^#/ && $1 != "name" && NF >= 3 {print "pub/" $1 "\t" $3}' data/published.tsv >> "$units"

# every run's root attributes (scalars; the scene text and multi-line strings are skipped)
for f in "$d"/*.h5; do
  [ -e "$f" ] || continue
  p=$(basename "$f" .h5)
  h5dump -A "$f" | awk -v p="$p" '
    /^   ATTRIBUTE "/ {name = $0; sub(/^   ATTRIBUTE "/, "", name); sub(/".*$/, "", name); want = 1; next}
    /^   (GROUP|DATASET) / {want = 0}
    want && /^ *\(0\): / {
      v = $0; sub(/^ *\(0\): /, "", v); want = 0
      if (v ~ /^"/) { if (v !~ /"$/ || length(v) < 2) next; v = substr(v, 2, length(v) - 2) }
      if (length(v) > 80) next
      print "h5/" p "/" name "\t" v
    }' >> "$vals"
done

# published values and where in the paper they stand
awk -F'\t' '!/^#/ && $1 != "name" && NF >= 2 {print "pub/" $1 "\t" $2; print "pub/" $1 "/source\t" $4; print "pub/" $1 "/unit\t" $3}' \
  data/published.tsv >> "$vals"

# the machine: package versions, compiler, LaTeX, the code's git version
for pkg in gcc libgsl-dev libhdf5-dev hdf5-tools liblbfgs-dev libarpack2-dev libopenblas-dev liblapack-dev \
           libqhull-dev libconfig-dev check gnuplot-nox libosmesa6-dev libpng-dev texlive-latex-base; do
  v=$(dpkg-query -W -f='${Version}' "$pkg" 2>/dev/null || true)
  printf 'sw/%s\t%s\n' "$pkg" "${v:-not installed}" >> "$vals"
done
printf 'sw/cc\t%s\n' "$(${CC:-cc} -dumpfullversion 2>/dev/null || ${CC:-cc} -dumpversion)" >> "$vals"
printf 'sw/pdftex\t%s\n' "$(pdflatex --version 2>/dev/null | head -n 1)" >> "$vals"
printf 'sw/debian\t%s\n' "$(cat /etc/debian_version 2>/dev/null || echo unknown)" >> "$vals"
printf 'git/describe\t%s\n' "$(git describe --always --dirty 2>/dev/null || echo unknown)" >> "$vals"
printf 'git/src\t%s\n' "$(git log -1 --format=%h -- src 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- src 2>/dev/null || echo -dirty)" >> "$vals"
printf 'quality\t%s\n' "$q" >> "$vals"
printf 'figs\t%s\n' "$(echo $figs | sed 's/ /, /g')" >> "$vals"

# tables: NAME <TAB> file (optional ones: make target to build them when absent)
tabs=$tmp/tables.tsv
{
  printf 'tab/fig-8-delta\t%s\t-\n' "$d/fig-8-delta-table.tsv"
  printf 'tab/fig-11-disk\t%s\t-\n' "$d/fig-11-disk.tsv"
  printf 'tab/fig-11-bead9\t%s\t-\n' "$d/fig-11-bead9.tsv"
  printf 'tab/bench\t%s\tmake bench\n' data/bench.tsv
  printf 'tab/tradeoff-swim\t%s\tmake tradeoff-swim\n' data/tradeoff-swim.tsv
  printf 'tab/tradeoff-swim-fig10\t%s\tmake tradeoff-swim\n' data/tradeoff-swim-fig10-draft.tsv
  printf 'tab/tradeoff\t%s\tmake tradeoff\tlong\n' data/tradeoff.tsv
  printf 'tab/converge\t%s\tmake converge\n' "$d/converge-table.tsv"
  printf 'tab/converge-headline\t%s\tmake converge-headline\n' "$d/converge-headline-table.tsv"
} > "$tabs"

cmpfile=${SD_COMPARE:-paper/compare.tsv}   # (tests/paper-check.sh points it at a faulty copy)
sumfile=${SD_SUMMARY:-paper/summary.tsv}
rows=$tmp/compare-rows.tsv
verd=$tmp/verdict-rows.tsv
awk -F'\t' -v tabs="$tabs" -v cmpfile="$cmpfile" -v sumfile="$sumfile" -v unitsfile="$units" -v rowsfile="$rows" -v verdfile="$verd" -v figs="$figs" -v data="$d" \
    -v qual="$q" -v convq=figures/fig-converge/quantities.tsv -v convfig="$([ -s figures/fig-converge/$q/fig-converge.pdf ] && echo 1 || echo 0)" '
function floor_(x) { return (x == int(x)) ? x : (x < 0 ? int(x) - 1 : int(x)) }
function abs_(x) { return x < 0 ? -x : x }
function log10_(x) { return log(x) / log(10) }
function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
function tex(s,   t) {
  t = s
  gsub(/\\/, "\001", t); gsub(/[_%&#${}]/, "\\\\&", t); gsub(/\001/, "\\textbackslash{}", t)
  gsub(/\^/, "\\textasciicircum{}", t); gsub(/~/, "\\textasciitilde{}", t)
  gsub(/->/, "$\\to$", t); gsub(/</, "$<$", t); gsub(/>/, "$>$", t)
  return t
}
# numbers: integers as they are, |x| in [1e-3, 1e4) with four significant digits (values near 1
# with three significant digits of x - 1), others as m x 10^e with three digits; every value as it
# is (a zero to rounding is the business of residue() below)
function fmt(s,   v, a, e, m, dd, str, n, L, i) {
  if (s ~ /, / && !isnum(s)) {   # a list of numbers ("400, 600, 1000")
    n = split(s, L, /, /); str = ""
    for (i = 1; i <= n; i++) { if (!isnum(L[i])) return tex(s); str = str (i > 1 ? ", " : "") fmt(L[i]) }
    return str
  }
  if (!isnum(s)) return tex(s)
  v = s + 0; a = abs_(v)
  if (v == 0) return "\\ensuremath{0}"
  if (v == int(v) && a < 1e7) return sprintf("\\ensuremath{%d}", v)
  if (a >= 1e-3 && a < 1e4) {
    if (a > 0.9 && a < 1.1) {
      dd = 2 - floor_(log10_(abs_(a - 1)) + 1e-12); if (dd > 6) dd = 6; if (dd < 3) dd = 3
      str = sprintf("%." dd "f", v)
    } else str = sprintf("%.4g", v)
    return "\\ensuremath{" str "}"
  }
  e = floor_(log10_(a) + 1e-12); m = v / (10 ^ e)
  str = sprintf("%.3g", m)
  if (abs_(str + 0) >= 10) { e++; str = sprintf("%.3g", v / (10 ^ e)) }
  return "\\ensuremath{" str "\\times10^{" e "}}"
}
# an uncertainty: two significant digits
function fmt2(s,   v, e) {
  if (!isnum(s) || s + 0 == 0) return fmt(s)
  v = s + 0; e = floor_(log10_(abs_(v)) + 1e-12)
  return fmt(sprintf("%.10g", sprintf("%.2g", v) + 0))
}
# A rounding residue: a quantity that is zero by construction or symmetry and came out as
# rounding. Decided by the scale of the quantity: in the units of the simulation (R, k_out, eta R /
# k_out, T_sw, ... and pure numbers) the scale of a quantity is 1, so |x| < 1e-13 is rounding; a
# quantity in SI units (J, m, s, Pa, Hz, K, ...) has its own scale, and is never one.
function residue(name, s,   u) {
  if (!isnum(s) || s + 0 == 0 || abs_(s + 0) >= 1e-13) return 0
  u = (name in U) ? U[name] : ""
  if (u == "") return 0
  return u !~ /(^|[^A-Za-z_])(J|m|mm|um|nm|s|ms|Pa|kPa|MPa|Hz|K|kg|N|W)([^A-Za-z_]|$)/
}
# a value for the report: a rounding residue as zero with its bound (NAME/value keeps the number)
function fmtv(name, s) { return residue(name, s) ? "\\ensuremath{0\\ (|\\cdot|<10^{-13})}" : fmt(s) }
# a unit as printed: k_out R^2 -> $k_\mathrm{out}$ R$^{2}$, um/s -> $\mu$m/s, kg/m^3 -> kg/m$^{3}$
function utex(u,   t) {
  t = u
  gsub(/k_out/, "\001", t); gsub(/k_in/, "\002", t); gsub(/um/, "\003", t)
  while (match(t, /\^-?[0-9]+/)) t = substr(t, 1, RSTART - 1) "\004" substr(t, RSTART + 1, RLENGTH - 1) "\005" substr(t, RSTART + RLENGTH)
  gsub(/\001/, "$k_\\mathrm{out}$", t); gsub(/\002/, "$k_\\mathrm{in}$", t); gsub(/\003/, "$\\mu$m", t)
  gsub(/\004/, "$^{", t); gsub(/\005/, "}$", t)
  return t
}
# a table column header in words (the TSV headers are names with units in brackets)
function hname(h,   u, t) {
  u = ""; if (h ~ /\[.*\]$/) { u = h; sub(/^[^[]*\[/, "", u); sub(/\]$/, "", u); sub(/\[.*$/, "", h) }
  if (h == "h_over_R") t = "$h/R$"
  else if (h == "gamma_FvK") t = "$\\gamma_\\mathrm{FvK}$"
  else if (h == "alpha_max") t = "$\\alpha_\\mathrm{max}$"
  else if (h == "dz" ) t = "$\\Delta z$"
  else if (h == "dz_max") t = "largest $\\Delta z$"
  else if (h == "dz_com_per_cycle") t = "$\\Delta z_\\mathrm{CoM}$ per cycle"
  else if (h == "dz_snap") t = "$\\Delta z$ after the snap"
  else if (h == "dz_com_cycle1") t = "cycle 1"
  else if (h == "dz_com_cycle2") t = "cycle 2"
  else if (h == "dz_com_cycle3") t = "cycle 3"
  else if (h == "alpha_snap") t = "$\\alpha_\\mathrm{snap}$"
  else if (h == "delta_max") t = "$\\delta_\\mathrm{max}$"
  else if (h == "alpha_c_f") t = "$\\alpha_{c,f}$"
  else if (h == "alpha_c2_f") t = "$\\alpha_{c2,f}$"
  else if (h == "alpha_c3_f") t = "$\\alpha_{c3,f}$"
  else t = "\\textit{" tex(h) "}"
  return t (u != "" ? " [$" (u == "R" ? "R" : tex(u)) "$]" : "")
}
# a scene value (a word of the scene file) in the words of the report
function hval(name, v) {
  if (name ~ /kappa_from$/) { gsub(/k_out/, "$k_\\mathrm{out}$", v); gsub(/k_in/, "$k_\\mathrm{in}$", v); return v }
  if (name ~ /frame\.weight$/) return v == "vertex_area" ? "$A_i/3$" : (v == "star_area" ? "the whole star $A_i$" : tex(v))
  if (name ~ /stokes\.mobility$/) return v == "rpy" ? "RPY" : (v == "paper" ? "as printed" : tex(v))
  if (name ~ /swim\.integrator$/) return v == "quasistatic" ? "quasi-static" : (v == "euler" ? "explicit Euler" : (v == "rkf45" ? "RKF45" : (v == "continuation" ? "continuation" : tex(v))))
  if (name ~ /swim\.release$/) return v == "instability" ? "at the instability" : (v == "max" ? "at $\\alpha_\\mathrm{max}$" : (v == "paper" ? "the paper protocol" : tex(v)))
  if (name ~ /swim\.snap$/) return v == "tolerance" ? "force threshold" : (v == "arrive" ? "arrival" : tex(v))
  if (name ~ /swelling\.mode$/) return v == "homogeneous" ? "homogeneously" : (v == "inner_outer" ? "inner disk by $\\alpha$, annulus by $1/\\alpha$" : tex(v))
  return ""
}
function put(name, text) { printf "\\sdset{%s}{%s}\n", name, text; have[name] = 1 }
function setd(name, v) { V[name] = v; put(name, fmt(sprintf("%.10g", v))) }
function setu(name, v, unit) { setd(name, v); U[name] = unit }
# a comparison rows basis, read from the values name: per cycle, in total (all cycles), or neither
function basis(name) { return name ~ /per_cycle/ ? "per cycle" : (name ~ /all_cycles|_total$/ ? "total" : "-") }
function nunit(u) { gsub(/ /, "", u); return (u == "" || u == "-") ? "1" : u }
# the reports name of a scene parameter that a comparison row lists when it differs from the papers
function pname(k) {
  sub(/^.*\//, "", k)
  if (k == "mesh.n_B") return "$n_B$"
  if (k == "swim.steps") return "$\\alpha$ steps each way"
  if (k == "swim.cycles") return "cycles"
  if (k == "swim.alpha_max") return "$\\alpha_\\mathrm{max}$"
  if (k == "stokes.a_over_l0") return "$a/l_0$"
  if (k == "material.gamma_FvK") return "$\\gamma_\\mathrm{FvK}$"
  if (k == "frame.epsilon") return "$\\epsilon$"
  return "\\textbf{unnamed parameter}"
}
function need(name) { if (!(name in V)) { printf "paper/macros.sh: no value %s (from data/ or published.tsv)\n", name > "/dev/stderr"; bad = 1; return 0 } return V[name] + 0 }
# a table from a TSV: each "#" header line starts a new tabular, its columns named by the header;
# a column is right-aligned when its entries are numbers, left-aligned when they are words
function table(name, file, target, long,   line, nl, L, k, j, n, nh, m, i, c, hdr, out, nrow, b, e, al, num, wrd) {
  # long: one longtable that breaks across pages (one header only), else tabulars scaled to the line
  b = long ? "\\begin{longtable}{" : "\\fittable{\\begin{tabular}{"; e = long ? "\\end{longtable}" : "\\end{tabular}}"
  nl = 0; while ((getline line < file) > 0) L[++nl] = line
  close(file)
  out = ""; nrow = 0
  for (k = 1; k <= nl; k++) {
    if (L[k] !~ /^#/) continue
    line = L[k]; sub(/^# */, "", line); nh = split(line, c, "\t")
    # as many columns as the widest row of the block (a header may name fewer)
    n = nh; for (j = k + 1; j <= nl && L[j] !~ /^#/; j++) { m = split(L[j], C2, "\t"); if (m > n) n = m }
    hdr = ""; for (i = 1; i <= n; i++) hdr = hdr (i > 1 ? " & " : "") (i <= nh ? hname(c[i]) : "")
    al = ""
    for (i = 1; i <= n; i++) {
      num = 0; wrd = 0
      for (j = k + 1; j <= nl && L[j] !~ /^#/; j++) { split(L[j], C2, "\t"); if (isnum(C2[i])) num++; else if (C2[i] != "") wrd++ }
      al = al ((i > 1 && num >= wrd) ? "r" : "l")
    }
    if (out != "") out = out "\\par\\smallskip "
    out = out b al "}\\toprule " hdr " \\\\\\midrule " (long ? "\\endhead " : "")
    # one precision per column: the most decimals any entry of a plain-decimal column needs
    for (i = 1; i <= n; i++) {
      DEC[i] = -1
      for (j = k + 1; j <= nl && L[j] !~ /^#/; j++) {
        split(L[j], C2, "\t"); if (C2[i] == "") continue
        if (!isnum(C2[i])) { DEC[i] = -2; break }
        f_ = fmt(C2[i]); if (f_ ~ /times10|cdot/) { DEC[i] = -2; break }
        sub(/^\\ensuremath\{/, "", f_); sub(/\}$/, "", f_)
        d_ = (f_ ~ /\./) ? length(f_) - index(f_, ".") : 0
        if (d_ > DEC[i]) DEC[i] = d_
      }
    }
    for (j = k + 1; j <= nl && L[j] !~ /^#/; j++) {
      n = split(L[j], c, "\t"); hdr = ""
      for (i = 1; i <= n; i++) hdr = hdr (i > 1 ? " & " : "") (i == 1 ? tex(c[i]) : (DEC[i] >= 1 && isnum(c[i]) ? "\\ensuremath{" sprintf("%." DEC[i] "f", c[i]) "}" : fmt(c[i])))
      out = out hdr " \\\\ "; nrow++
    }
    out = out "\\bottomrule" e
  }
  put(name "/built", out != "" ? "1" : "0")
  if (out != "") { put(name, out); put(name "/rows", nrow) }
  else if (target == "-") { printf "paper/macros.sh: %s is missing or has no header\n", file > "/dev/stderr"; bad = 1 }
  else { put(name, "\\sdnotbuilt{" tex(target) "}"); put(name "/rows", 0) }
}
BEGIN {
  while ((getline line < unitsfile) > 0) { split(line, c, "\t"); U[c[1]] = c[2] }
  close(unitsfile)
}
{
  V[$1] = $2; hv = ($1 ~ /^h5\//) ? hval($1, $2) : ""
  put($1, hv != "" ? hv : ($1 ~ /_err$/ ? fmt2($2) : fmtv($1, $2)))
  if (hv == "" && residue($1, $2)) put($1 "/value", fmt($2))
}
END {
  # ---- derived numbers (formulas stated in the report next to each) ----
  nu = 1 / 3   # Poisson ratio of the triangular spring lattice (Y_2D = 2k/sqrt 3, nu = 1/3)
  # fig 6: (alpha_c,e - 1) gamma_FvK, one material, at the largest gamma_FvK computed
  gmax = 0
  for (k in V) if (k ~ /^fig-6\/alpha_c_e_g[0-9]+_k1$/) { g = k; sub(/^fig-6\/alpha_c_e_g/, "", g); sub(/_k1$/, "", g); if (g + 0 > gmax) gmax = g + 0 }
  if (gmax > 0) {
    setd("d/fig6_gamma_max", gmax)
    setd("d/fig6_prefactor_k1", (V["fig-6/alpha_c_e_g" gmax "_k1"] - 1) * gmax)
    # the fig 6 table: (alpha_c,e - 1) gamma_FvK for every gamma, k_in/k_out and convention
    ng = 0; for (k in V) if (k ~ /^fig-6\/alpha_c_e_g[0-9]+_k1$/) { g = k; sub(/^fig-6\/alpha_c_e_g/, "", g); sub(/_k1$/, "", g); G[++ng] = g + 0 }
    for (i = 1; i <= ng; i++) for (j = i + 1; j <= ng; j++) if (G[j] < G[i]) { t = G[i]; G[i] = G[j]; G[j] = t }
    # the materials k_in/k_out of the runs, from the result names (alpha_c_e_gG_kK), ascending
    nk_ = 0; for (k in V) if (k ~ /^fig-6\/alpha_c_e_g[0-9]+_k[0-9.]+$/) { kr = k; sub(/^.*_k/, "", kr); if (!(kr in KSEEN)) { KSEEN[kr] = 1; KR[++nk_] = kr } }
    for (i = 1; i <= nk_; i++) for (j = i + 1; j <= nk_; j++) if (KR[j] + 0 < KR[i] + 0) { t = KR[i]; KR[i] = KR[j]; KR[j] = t }
    cs_ = "r"; for (j = 1; j <= nk_; j++) cs_ = cs_ "rr"
    out = "\\fittable{\\begin{tabular}{" cs_ "}\\toprule $\\gamma_\\mathrm{FvK}$"
    for (j = 1; j <= nk_; j++) out = out " & \\multicolumn{2}{c}{$k_\\mathrm{in}/k_\\mathrm{out}=" KR[j] "$}"
    out = out " \\\\ $\\kappa_B$ from:"
    for (j = 1; j <= nk_; j++) out = out " & $k_\\mathrm{out}$ & $k_\\mathrm{in}$"
    out = out " \\\\\\midrule "
    for (i = 1; i <= ng; i++) {
      out = out fmt(G[i])
      for (j = 1; j <= nk_; j++) {
        a1 = "fig-6/alpha_c_e_g" G[i] "_k" KR[j]; a2 = a1 "_kappa_in"
        out = out " & " ((a1 in V) ? fmt(sprintf("%.4g", (V[a1] - 1) * G[i])) : "--") " & " ((a2 in V) ? fmt(sprintf("%.4g", (V[a2] - 1) * G[i])) : "--")
      }
      out = out " \\\\ "
    }
    put("tab/fig-6", out "\\bottomrule\\end{tabular}}")
    # every material at the largest gamma_FvK, both conventions (the paper: "good agreement" for k_in/k_out < 1)
    for (j = 1; j <= nk_; j++) {
      a1 = "fig-6/alpha_c_e_g" gmax "_k" KR[j]; a2 = a1 "_kappa_in"
      if (a1 in V) setu("d/fig6_prefactor_k" KR[j], (V[a1] - 1) * gmax, "1")
      if (a2 in V) setu("d/fig6_prefactor_k" KR[j] "_kappa_in", (V[a2] - 1) * gmax, "1")
    }
    U["d/fig6_prefactor_k1"] = "1"
    # the trend of the one-material value with gamma_FvK (d/fig6_trend, below): across the theory,
    # towards it or away from it
    gmin = G[1]; th = need("pub/alpha_c_e_theory_prefactor")
    pmin = (V["fig-6/alpha_c_e_g" gmin "_k1"] - 1) * gmin; pmax = V["d/fig6_prefactor_k1"]
    setd("d/fig6_gamma_min", gmin); setd("d/fig6_prefactor_k1_gmin", pmin)
    setd("d/fig6_dev_gmin_pct", 100 * (pmin - th) / th); setd("d/fig6_dev_gmax_pct", 100 * (pmax - th) / th)
    # what the one-material series does over gamma_FvK: where it crosses the theory, how its last two values differ
    cw = ""
    for (i = 2; i <= ng; i++) {
      p0 = (V["fig-6/alpha_c_e_g" G[i - 1] "_k1"] - 1) * G[i - 1]; p1 = (V["fig-6/alpha_c_e_g" G[i] "_k1"] - 1) * G[i]
      if ((p0 - th) * (p1 - th) < 0) cw = cw (cw != "" ? " and " : "") "between $\\gamma_\\mathrm{FvK}=" fmt(G[i - 1]) "$ and $" fmt(G[i]) "$"
    }
    put("d/fig6_cross_words", cw != "" ? "crosses the theory " cw : "stays on one side of the theory")
    put("d/fig6_trend", cw != "" ? "crosses" : (abs_(pmax - th) < abs_(pmin - th) ? "approaches" : "moves away from"))
    if (ng >= 2) {
      plast = (V["fig-6/alpha_c_e_g" G[ng - 1] "_k1"] - 1) * G[ng - 1]
      setd("d/fig6_last_two_pct", 100 * abs_(pmax - plast) / th)
      setd("d/fig6_gamma_last2", G[ng - 1])
      setd("d/fig6_prefactor_k1_last2", plast)
    }
    for (j = 1; j <= nk_; j++) if (KR[j] + 0 != 1) {
      a1 = "fig-6/alpha_c_e_g600_k" KR[j]; a2 = a1 "_kappa_in"
      if ((a1 in V) && (a2 in V)) setd("d/fig6_kappa_ratio_g600_k" KR[j], (V[a1] - 1) / (V[a2] - 1))
      setd("d/fig6_inv_k" KR[j], 1 / KR[j])
    }
  }
  # fig 10: the energy of our reading of eps, the distance, the other reading
  if ("h5/fig-10/frame.epsilon" in V) {
    setd("d/fig10_eps_energy", V["h5/fig-10/frame.epsilon"] * 3.14159265358979 * V["h5/fig-10/frame.R_c"] ^ 2)
    setd("d/fig10_A_c", 3.14159265358979 * V["h5/fig-10/frame.R_c"] ^ 2)
    U["d/fig10_eps_energy"] = "k_out R^2"
    # the depth the disk feels: eps times the weights actually simulated (fig 8s mesh)
    if ("fig-8/attraction_area" in V) {
      # (its size in per cent, and whether the weights of the mesh add up to less or more than pi R_c^2)
      setd("d/attraction_area_diff_pct", 100 * abs_(1 - V["fig-8/attraction_area"] / V["d/fig10_A_c"]))
      put("d/attraction_area_less_more", V["fig-8/attraction_area"] < V["d/fig10_A_c"] ? "less" : "more")
      setd("d/fig10_depth_simulated", V["h5/fig-10/frame.epsilon"] * V["fig-8/attraction_area"])
    }
    # the permeability at the n_B of the run, when it was computed there
    nb10 = V["h5/fig-10/mesh.n_B"] + 0
    if (("fig-10/permeability_nB" nb10) in V) put("d/fig10_perm_used", "$|j_S/j_P|=" fmt(V["fig-10/permeability_nB" nb10]) "$")
    else if (nb10 < 40) put("d/fig10_perm_used", "not computed; above the value at $n_B=40$, since it falls with $n_B$")
    else put("d/fig10_perm_used", "not computed at this $n_B$ (it lies between the neighbouring values above)")
    # the headline comparison, per cycle against per cycle; THE factor of the report
    # (k10: the result the headline row compares; switch it here when the swimming disk writes another)
    k10 = "fig-10/dz_com_per_cycle"
    setu("d/fig10_dz_per_cycle_abs", abs_(need(k10)), "R")
    # the per-cycle variants the swimming disk may write besides (each shown when present)
    split("instability release_c2f release_max paper", VR, " "); split("from the instability|released at $\\alpha_{c2,f}$|released at $\\alpha_\\mathrm{max}$|the paper\047s protocol", VW, "|")
    vt = ""
    for (i = 1; i <= 4; i++) if (("fig-10/dz_com_per_cycle_" VR[i]) in V)
      vt = vt (vt != "" ? "; " : "") VW[i] ": $" fmt(V["fig-10/dz_com_per_cycle_" VR[i]]) "R$"
    put("d/fig10_variants", vt != "" ? "Per cycle with the other snap definitions: " vt "." : "")
    setu("d/fig10_pub_dz_per_cycle", need("pub/fig10_dz_com_all_cycles_abs") / need("pub/fig10_cycles"), "R")
    setd("d/fig10_factor", V["d/fig10_pub_dz_per_cycle"] / V["d/fig10_dz_per_cycle_abs"])
    setd("d/fig10_cycles_in_mean", V["h5/fig-10/swim.cycles"] > 1 ? V["h5/fig-10/swim.cycles"] - 1 : 1)
    # each reading against the published distance per cycle, in words: "1.22 times" or "a factor 115 less than"
    split("release_max paper instability", RD, " ")
    for (i = 1; i <= 3; i++) if (("fig-10/dz_com_per_cycle_" RD[i]) in V) {
      r = abs_(V["fig-10/dz_com_per_cycle_" RD[i]]) / V["d/fig10_pub_dz_per_cycle"]
      setu("d/fig10_dz_per_cycle_" RD[i] "_abs", abs_(V["fig-10/dz_com_per_cycle_" RD[i]]), "R")
      put("d/fig10_vs_pub_" RD[i], r >= 1 ? "$" fmt(sprintf("%.3g", r)) "$ times" : "a factor $" fmt(sprintf("%.3g", 1 / r)) "$ less than")
    }
    # the thermal disk (noise and rate together) against the published distance per cycle: the factor
    # short at 10 kPa, and the smallest and largest factor over its readings (10 and 100 kPa, the
    # hydrogel geometry, the other reading of eps)
    if ("fig-thermal/net_per_cycle_noise_rate_Y10kPa" in V) {
      setd("d/noise_rate_factor", sprintf("%.3g", V["d/fig10_pub_dz_per_cycle"] / abs_(V["fig-thermal/net_per_cycle_noise_rate_Y10kPa"])))
      fmin = ""; fmax = ""
      split("Y10kPa Y100kPa hydrogel_geometry eps_area", NRR, " ")
      for (i = 1; i <= 4; i++) if (("fig-thermal/net_per_cycle_noise_rate_" NRR[i]) in V && V["fig-thermal/net_per_cycle_noise_rate_" NRR[i]] != 0) {
        f = V["d/fig10_pub_dz_per_cycle"] / abs_(V["fig-thermal/net_per_cycle_noise_rate_" NRR[i]])
        if (fmin == "" || f < fmin) fmin = f
        if (fmax == "" || f > fmax) fmax = f
      }
      if (fmin != "") { setd("d/noise_rate_factor_min", sprintf("%.3g", fmin)); setd("d/noise_rate_factor_max", sprintf("%.3g", fmax)) }
    }
    # the phase table: the net of the first cycle split by phase, each part and the net in 10^-6 R with
    # three decimals (10^-9 R), fine enough that the printed parts add up to the printed net within
    # their rounding (the parts are 10^5 times the net)
    split("snap_up dome_up dome_down snap_down flat", PH, " ")
    split(":fig-10 _release_c2f:fig-10-release-c2f _release_max:fig-10-release-max", RR, " ")
    for (i = 1; i <= 3; i++) {
      split(RR[i], rr, ":")
      if (!((rr[2] "/dz_com_cycle1") in V)) continue
      for (k = 1; k <= 5; k++) if (("fig-10/dz_phase_" PH[k] rr[1]) in V)
        put("d/fig10_phase_" PH[k] rr[1] "_uR", "\\ensuremath{" sprintf("%.3f", V["fig-10/dz_phase_" PH[k] rr[1]] * 1e6) "}")
      put("d/fig10_phase_net" rr[1] "_uR", "\\ensuremath{" sprintf("%.3f", V[rr[2] "/dz_com_cycle1"] * 1e6) "}")
    }
    # the alpha step study: the differences between the runs with 1, 1/2 and 1/4 of the steps
    if ("fig-10/dz_com_per_cycle_half_steps" in V && "fig-10/dz_com_per_cycle_quarter_steps" in V) {
      setu("d/fig10_da_diff12", V["fig-10/dz_com_per_cycle"] - V["fig-10/dz_com_per_cycle_half_steps"], "R")
      setu("d/fig10_da_diff24", V["fig-10/dz_com_per_cycle_half_steps"] - V["fig-10/dz_com_per_cycle_quarter_steps"], "R")
    }
    if ("fig-10/dz_com_per_cycle_release_max" in V && V["fig-10/dz_com_per_cycle_instability"] != 0)
      setd("d/fig10_release_growth", abs_(V["fig-10/dz_com_per_cycle_release_max"] / V["fig-10/dz_com_per_cycle_instability"]))
    if ("fig-10-eps-area/dz_com_per_cycle" in V) {
      r = V["fig-10-eps-area/dz_com_per_cycle"] / V["fig-10/dz_com_per_cycle"]
      setd("d/fig10_eps_factor", abs_(r) >= 1 ? abs_(r) : 1 / abs_(r))
      put("d/fig10_eps_words", (abs_(r) >= 1 ? "more" : "less") (r < 0 ? ", in the opposite direction" : ""))
    }
    # the (dz)^3 line at the height right after the snap of the scene reading (the one definition of dz
    # against which a net is set: the model choices of the report, point 7)
    cc = need("pub/fig11_prefactor_c"); dz = need("fig-10/dz_snap")
    setd("d/fig10_cubic_prediction", cc * dz ^ 3)
    if ("fig-10/dz_snap_release_max" in V) { setd("d/fig10_cubic_prediction_max", cc * V["fig-10/dz_snap_release_max"] ^ 3); U["d/fig10_cubic_prediction_max"] = "R" }
    setd("d/fig10_ours_c", abs_(need("fig-10/dz_com_per_cycle")) / dz ^ 3)
  }
  # fig 10: cycles whose dome snapped the other way (towards -z, against the papers assumption):
  # the centre of mass at the top of the cycle (alpha_max, t = k - 1/2) below its start (t = k - 1)
  split("fig-10 fig-10-eps-area", RUNS10, " ")
  for (i = 1; i <= 2; i++) {
    file = data "/" RUNS10[i] "-swim.dat"; nz = 0
    while ((getline line < file) > 0) { if (line ~ /^#/) continue; n = split(line, c, /[ \t]+/); if (n >= 3) { TT[++nz] = c[1] + 0; ZZ[nz] = c[3] + 0 } }
    close(file)
    if (!nz) continue
    ncy = int(TT[nz] + 0.5); inv = 0; zmin = 0
    for (k = 1; k <= ncy; k++) {
      z0 = ""; zt = ""
      for (j = 1; j <= nz; j++) {
        if (abs_(TT[j] - (k - 1)) < 1e-9) z0 = ZZ[j]
        if (abs_(TT[j] - (k - 0.5)) < 1e-9) zt = ZZ[j]
        if (TT[j] >= k - 1 && TT[j] <= k && ZZ[j] < zmin) zmin = ZZ[j]
      }
      if (z0 != "" && zt != "" && zt < z0) inv++
    }
    tag = RUNS10[i] == "fig-10" ? "d/fig10" : "d/fig10_epsarea"
    setd(tag "_cycles_run", ncy); setd(tag "_inverted_cycles", inv); setd(tag "_zcom_min", zmin)
    # the first cycle is the one integrated (the later ones repeat it translated): which way its dome snapped
    inv1 = 0; z0 = ""; zt = ""
    for (j = 1; j <= nz; j++) { if (abs_(TT[j]) < 1e-9) z0 = ZZ[j]; if (abs_(TT[j] - 0.5) < 1e-9) zt = ZZ[j] }
    if (z0 != "" && zt != "" && zt < z0) inv1 = 1
    setd(tag "_inverted_cycle1", inv1)
    put(tag "_cycle1_side_words", inv1 ? "towards $-z$, against its seed" : "towards $+z$, as seeded")
  }
  # the summarys yes/no values: a genuine loop in fig 1; fig 5s dome stable below alpha_c,e by
  # more than one sweep step; fig 8s stable band below alpha_c,f
  if ("fig-1/hysteresis_width" in V) setd("d/fig1_hysteretic", V["fig-1/hysteresis_width"] > 0)
  if ("fig-5/alpha_c_e" in V) {
    setd("d/fig5_band", V["fig-5/alpha_c_e"] - V["fig-5/alpha_c_e_flatten"])
    setd("d/fig5_genuine", V["fig-5/alpha_c_e"] - V["fig-5/alpha_c_e_flatten"] > V["fig-5/d_alpha"])
    setd("d/fig5_pseudo_band", V["fig-5/alpha_c2_e"] - V["fig-5/alpha_c_e"])
  }
  # the features the paper describes for its swimming disk (the feature values of the summary): after the
  # snap the dome "slowly continues to grow" (a growth phase: the dome-up phase moves the disk), and
  # the flat state is released at its instability (at most one unstable mode when it snaps)
  if ("fig-10/dz_phase_dome_up" in V) setd("d/fig10_growth", abs_(V["fig-10/dz_phase_dome_up"]) > 0)
  if ("fig-10/dz_phase_dome_up_release_max" in V) setd("d/fig10_growth_release_max", abs_(V["fig-10/dz_phase_dome_up_release_max"]) > 0)
  if ("fig-10/unstable_modes_at_release" in V) setd("d/fig10_at_instability", V["fig-10/unstable_modes_at_release"] <= 1)
  if ("fig-10/unstable_modes_release_max" in V) setd("d/fig10_at_instability_release_max", V["fig-10/unstable_modes_release_max"] <= 1)
  # the claim that the distance per cycle does not depend on T_sw while the swelling is slow (low
  # Reynolds number): the dynamic protocol at the period of the paper (hydrogel disk, 10 kPa, many tau_h)
  # within 10 % of the net at its slowest period (the low-bias series)
  if ("fig-rate/net_per_cycle_paper_period_Y10kPa" in V && "fig-rate/net_per_cycle_slow_lowbias" in V && V["fig-rate/net_per_cycle_slow_lowbias"] != 0) {
    setd("d/rate_paper_over_slow", V["fig-rate/net_per_cycle_paper_period_Y10kPa"] / V["fig-rate/net_per_cycle_slow_lowbias"])
    setd("d/rate_quasistatic", abs_(V["fig-rate/net_per_cycle_paper_period_Y10kPa"] / V["fig-rate/net_per_cycle_slow_lowbias"] - 1) < 0.1)
  }
  if ("fig-8/alpha_c_f" in V) setd("d/fig8_genuine", V["fig-8/alpha_c3_f"] < V["fig-8/alpha_c_f"] && V["fig-8/genuine_band_stable_fraction"] > 0.5)
  # the pseudo-hysteresis band holds no sweep point when the sweep snaps at its first point above alpha_c,f
  if ("fig-8/pseudo_band_unstable_fraction" in V) put("d/fig8_pseudo_band", "a fraction $" fmt(V["fig-8/pseudo_band_unstable_fraction"]) "$ of the flat points is unstable (pseudo-hysteresis)")
  else if ("fig-8/alpha_c_f" in V) put("d/fig8_pseudo_band", "there is no sweep point: the sweep snaps at its first point above $\\alpha_{c,f}$, and there is no pseudo-hysteresis at this resolution")
  # fig 11 / 13: the prefactor the published 9-bead number implies if dz is the prescribed step
  if ("h5/fig-13/beads9.dz" in V) {
    dz = V["h5/fig-13/beads9.dz"]
    setd("d/fig13_implied_c_pub", abs_(need("pub/fig13_dz_com_per_cycle")) / dz ^ 3)
    setd("d/fig13_implied_c_ours", abs_(need("fig-13/dz_com_per_cycle")) / dz ^ 3)
    setd("d/fig13_ratio_rpy", V["fig-13/dz_com_per_cycle"] / need("pub/fig13_dz_com_per_cycle"))
    setd("d/fig13_ratio_paper", V["fig-13/dz_com_per_cycle_paper"] / need("pub/fig13_dz_com_per_cycle"))
  }
  if ("fig-11/prefactor_c" in V) setd("d/fig11_pub_over_c", need("pub/fig11_prefactor_c") / V["fig-11/prefactor_c"])
  # fig 8b: the simulated threshold over the linear theory (printed, and with the plane-stress
  # pre-stress), the range over the depths of each rim; fig 8c: the thresholds and barriers over the
  # depths of the attraction (the first and last rows of the table)
  split("pinned clamped", RIM8, " ")
  for (r8 = 1; r8 <= 2; r8++) {
    f8 = data "/fig-8-theory-" RIM8[r8] ".dat"; n8 = 0
    while ((getline line < f8) > 0) {
      if (line ~ /^#/) { if (line ~ /alpha_c_theory_printed/) { l8 = line; sub(/^# */, "", l8); nh8 = split(l8, H8, " "); for (i = 1; i <= nh8; i++) { hn = H8[i]; sub(/\[.*/, "", hn); C8[hn] = i } }; continue }
      split(line, c8, /[ \t]+/); if (!("alpha_c" in C8)) break
      a8 = c8[C8["alpha_c"]] - 1; pp8 = c8[C8["alpha_c_theory_printed"]] - 1; ps8 = c8[C8["alpha_c_theory_plane_stress"]] - 1
      if (pp8 <= 0 || ps8 <= 0) continue
      n8++; rp = a8 / pp8; rs = a8 / ps8
      if (n8 == 1 || rp < rpmin) rpmin = rp; if (n8 == 1 || rp > rpmax) rpmax = rp
      if (n8 == 1 || rs < rsmin) rsmin = rs; if (n8 == 1 || rs > rsmax) rsmax = rs
    }
    close(f8)
    if (n8) { setd("d/fig8b_" RIM8[r8] "_over_printed_min", rpmin); setd("d/fig8b_" RIM8[r8] "_over_printed_max", rpmax)
              setd("d/fig8b_" RIM8[r8] "_over_planestress_min", rsmin); setd("d/fig8b_" RIM8[r8] "_over_planestress_max", rsmax) }
  }
  f8 = data "/fig-8-cont-eps-table.tsv"; n8 = 0
  while ((getline line < f8) > 0) { if (line ~ /^#/) continue; n8++; m8 = split(line, e8, "\t"); for (i = 1; i <= m8; i++) E8[n8, i] = e8[i] }
  close(f8)
  if (n8 >= 2) {
    setd("d/fig8c_eps_min", E8[1, 1]); setd("d/fig8c_eps_max", E8[n8, 1])
    setd("d/fig8c_acf_min", E8[1, 2]); setd("d/fig8c_acf_max", E8[n8, 2])
    setd("d/fig8c_fold_min", E8[1, 3]); setd("d/fig8c_fold_max", E8[n8, 3])
    le = log(E8[n8, 1] / E8[1, 1])
    # the band: which of its ends the depth moves (an end that moves by less than a tenth of the other one stays)
    da8 = E8[n8, 2] - E8[1, 2]; df8 = E8[n8, 3] - E8[1, 3]; da8 = da8 < 0 ? -da8 : da8; df8 = df8 < 0 ? -df8 : df8
    put("d/fig8c_band_words", df8 < 0.1 * da8 ? "the attraction moves the upper end of the genuine band, not its lower one" : da8 < 0.1 * df8 ? "the attraction moves the lower end of the genuine band, not its upper one" : "the attraction moves both ends of the genuine band")
    setd("d/fig8c_barrier_flat_exponent", log(E8[n8, 4] / E8[1, 4]) / le); setd("d/fig8c_barrier_dome_exponent", log(E8[n8, 5] / E8[1, 5]) / le)
  }
  # the disks of fig 11 (the table of the seven disks released at alpha_c,f): how far each is driven past
  # its threshold, (alpha_max - 1)/(alpha_c,f - 1), and where |net per cycle| is largest in h (a power
  # law in h is quoted only when |net| grows with h over every disk)
  f11 = data "/fig-11-disk.tsv"; n11 = 0; mono = 1; pk = -1
  while ((getline line < f11) > 0) {
    if (line ~ /^#/) { split(substr(line, 3), H11, "\t"); for (i in H11) COL11[H11[i]] = i; continue }
    split(line, c11, "\t"); if (!(("alpha_c_f" in COL11) && ("alpha_max" in COL11))) break
    am = c11[COL11["alpha_max"]]; ac = c11[COL11["alpha_c_f"]]; nt = c11[COL11["dz_com_per_cycle[R]"]]
    if (am !~ /^[-+0-9.eE]+$/ || ac !~ /^[-+0-9.eE]+$/ || ac + 0 <= 1) continue
    m11 = (am - 1) / (ac - 1); n11++
    if (n11 == 1 || m11 < mmin) mmin = m11; if (n11 == 1 || m11 > mmax) mmax = m11
    if (nt ~ /^[-+0-9.eE]+$/) { a = (nt < 0 ? -nt : nt); if (pk >= 0 && a < pk) mono = 0; if (a > pk) { pk = a; hpk = c11[1] } }
  }
  close(f11)
  if (n11 > 0) { setd("d/fig11_drive_multiple_min", mmin); setd("d/fig11_drive_multiple_max", mmax) }
  if ("fig-11/exponent_dz_com_h" in V) put("d/fig11_net_h_words", mono ? "$|\\Delta z_\\mathrm{CoM}|\\propto h^q$ with $q=" fmt(V["fig-11/exponent_dz_com_h"]) "$ (the text: 3)" : "$|\\Delta z_\\mathrm{CoM}|$ is largest at $h/R=" fmt(hpk) "$ and falls beyond it, so no power law in $h$ describes it (the text: $h^3$)")
  # table 1: signs
  if ("table-1/gamma_disk_12" in V) {
    split("bead9_23 bead9_31 disk_12 disk_23 disk_31", PH, " "); same = 0
    for (i = 1; i <= 5; i++) if (V["table-1/gamma_" PH[i]] * need("pub/table1_gamma_" PH[i]) > 0) same++
    setd("d/t1_same_sign", same); setd("d/t1_compared", 5)
    setd("d/t1_ratio_bead9_23", V["table-1/gamma_bead9_23"] / need("pub/table1_gamma_bead9_23"))
    setd("d/t1_ratio_bead9_31", V["table-1/gamma_bead9_31"] / need("pub/table1_gamma_bead9_31"))
  }
  # table 1: every ratio to the published value
  split("bead9_12 bead9_23 bead9_31 disk_12 disk_23 disk_31", PH6, " ")
  # (ours a rounding residue: no ratio)
  for (i = 1; i <= 6; i++) if (("table-1/gamma_" PH6[i]) in V && need("pub/table1_gamma_" PH6[i]) != 0) {
    if (residue("table-1/gamma_" PH6[i], V["table-1/gamma_" PH6[i]])) put("d/t1_ratio_" PH6[i], "--")
    else setd("d/t1_ratio_" PH6[i], V["table-1/gamma_" PH6[i]] / V["pub/table1_gamma_" PH6[i]])
  }
  # fig 14: the zeros of the in-plane velocity (x z type bead_distance; type 1 = saddle, 2 = vortex)
  for (i = 1; i <= 6; i++) {
    file = data "/fig-14-zeros_" PH6[i] ".dat"; ns = 0; nv = 0; nb = 0; zl = ""
    while ((getline line < file) > 0) {
      if (line ~ /^#/) continue
      n = split(line, c, /[ \t]+/); if (n < 3) continue
      if (c[3] == 1) { ns++; if (c[2] + 0 < 0) { nb++; zl = zl (nb > 1 ? ", " : "") fmt(sprintf("%.3g", c[2])) } }
      else if (c[3] == 2) nv++
    }
    close(file)
    setd("d/fig14_" PH6[i] "_saddles", ns); setd("d/fig14_" PH6[i] "_vortices", nv)
    setd("d/fig14_" PH6[i] "_saddles_below", nb); put("d/fig14_" PH6[i] "_saddles_below_z", nb ? zl : "none")
    # a vortex centre inside the bead sheet (within one mesh spacing of the cross-sections beads, over
    # the disk) is likely flow through the sheet, not the vortex ring of a closed body
    nbd = 0; file = data "/fig-14-beads_" PH6[i] ".dat"
    while ((getline line < file) > 0) { if (line ~ /^#/) continue; n = split(line, c, /[ \t]+/); if (n >= 2) { BX[++nbd] = c[1] + 0; BZ[nbd] = c[2] + 0 } }
    close(file)
    l0 = (PH6[i] ~ /^disk/ && ("h5/fig-14/mesh.n_B" in V)) ? 2 * 3.14159265358979 / V["h5/fig-14/mesh.n_B"] : 0.1
    file = data "/fig-14-zeros_" PH6[i] ".dat"; non = 0; nin_ = 0
    while ((getline line < file) > 0) {
      if (line ~ /^#/) continue
      n = split(line, c, /[ \t]+/); if (n < 3 || c[3] != 2) continue
      best = -1; bx = 1e30
      for (j = 1; j <= nbd; j++) if (abs_(BX[j] - c[1]) < bx) { bx = abs_(BX[j] - c[1]); best = j }
      if (best > 0 && bx < l0 && abs_(c[2] - BZ[best]) < l0) nin_++; else { non++; if (c[2] + 0 < 0) { nbelow_++; VX[nbelow_] = c[1] + 0; VZ[nbelow_] = c[2] + 0 } }
    }
    close(file)
    # a vortex ring cuts the plane y = 0 in two centres mirror to each other (x -> -x, the same z):
    # the off-sheet centres below the centre of mass that have such a partner, within one spacing
    tolr = l0 > 0.05 ? l0 : 0.05
    for (j = 1; j <= nbelow_; j++) for (k = j + 1; k <= nbelow_; k++)
      if (abs_(VX[j] + VX[k]) < tolr && abs_(VZ[j] - VZ[k]) < tolr && VX[j] * VX[k] < 0 && PH6[i] ~ /^disk/) npair++
    setd("d/fig14_" PH6[i] "_vortices_in_sheet", nin_); setd("d/fig14_" PH6[i] "_vortices_off_sheet", non)
    if (PH6[i] ~ /^disk/) { stag_below += nb; voff += non; vin += nin_; vbelow += nbelow_ }
    nbelow_ = 0
  }
  setd("d/fig14_stagnation_below", stag_below > 0); setd("d/fig14_vortex_off_sheet", npair > 0); setd("d/fig14_disk_vortices_below", vbelow)
  setd("d/fig14_disk_vortex_pairs_below", npair)
  put("d/fig14_stagnation_words", stag_below > 0 ? "reproduces: a saddle lies below the centre of mass (last column)" : "does not reproduce: no saddle of the in-plane flow lies below the disk at any of the three instants")
  # fig 11: alpha_c,f against h from the eigenvalue root, when the runs record it
  if ("fig-11/exponent_alpha_c_f_h" in V) put("d/fig11_alpha_cf_words", "the root of the flat state\047s eigenvalue gives $\\alpha_{c,f}-1\\propto h^{" fmt(V["fig-11/exponent_alpha_c_f_h"]) "}$")
  else put("d/fig11_alpha_cf_words", "the root of the flat state\047s eigenvalue ($\\alpha_{c,f}$, independent of the kicks) is not recorded by these runs, so the claim $\\alpha_{c,f}-1\\propto h^2$ is not tested here")
  setd("d/fig14_disk_vortices_in_sheet", vin); setd("d/fig14_disk_vortices_off_sheet", voff)
  # ---- the energy barriers of fig 8 (continuation) in k_B T for the hydrogel disk: the unit k_out R^2
  # in k_B T comes with the results of fig 8 (the fig-8-results.tsv rule of the Makefile, R = diameter / 2,
  # k_out = (sqrt3/2) Y_3D h) ----
  if ("fig-8-cont/barrier_flat_max" in V) {
    for (j = 1; j <= 2; j++) {
      u = need(j == 1 ? "fig-8/barrier_kT_unit_hydrogel" : "fig-8/barrier_kT_unit_hydrogel_Y100kPa")
      setd("d/barrier_unit_kT_" (j == 1 ? "low" : "high"), u)
      setd("d/barrier_flat_max_kT_" (j == 1 ? "low" : "high"), need("fig-8-cont/barrier_flat_max") * u)
      setd("d/barrier_dome_max_kT_" (j == 1 ? "low" : "high"), need("fig-8-cont/barrier_dome_max") * u)
    }
  }
  # ---- the real hydrogel disk (sec. Stokesian dynamics and conclusions of the paper) ----
  if ("fig-10/tau_h" in V) {
    eta = need("pub/water_eta"); rho = need("pub/water_rho")
    f = need("pub/hydrogel_f_sw"); Rum = need("pub/hydrogel_diameter") / 2
    Ylo = need("pub/hydrogel_Y3D_low"); Yhi = need("pub/hydrogel_Y3D_high"); gp = need("pub/hydrogel_gamma_FvK")
    # speed = |dz_CoM per cycle| R f
    setd("d/hydrogel_R_um", Rum)
    setu("d/hydrogel_speed_paper", need("pub/fig10_dz_com_all_cycles_abs") / need("pub/fig10_cycles") * Rum * f, "um/s")
    setu("d/hydrogel_speed", abs_(need("fig-10/dz_com_per_cycle")) * Rum * f, "um/s")
    setd("d/hydrogel_dist_cycle_nm", abs_(V["fig-10/dz_com_per_cycle"]) * Rum * 1000)
    # tau_h: our run gives tau_h = T eta R / k_out (T = fig-10/tau_h); with k_out = (sqrt3/2) Y_3D h
    # and R/h = sqrt(gamma_FvK / (12 (1 - nu^2))): tau_h = C eta gamma_FvK^(3/2) / Y_3D with
    # C = T (2/sqrt3) / (sqrt(12 (1 - nu^2)) gamma_FvK), the prefactor that eq. tauh of the paper leaves out
    T = V["fig-10/tau_h"]; g = need("h5/fig-10/material.gamma_FvK"); b = 12 * (1 - nu * nu)
    C = T * (2 / sqrt(3)) / (sqrt(b) * g)
    setd("d/tau_sim", T); setd("d/gamma_sim", g); setd("d/h_over_R_sim", sqrt(b / g))
    setd("d/tau_prefactor_C", C)
    setd("d/tau_h_phys_low", C * eta * gp ^ 1.5 / Ylo)
    # seconds per eta R / k_out at Y_3D = 100 kPa: the one factor that turns T into tau_h, also for
    # the limit of T from make converge (the n_B -> infinity column of the row hg_tau)
    setd("d/tau_h_s_per_unit_high", (2 / sqrt(3)) / (sqrt(b) * g) * eta * gp ^ 1.5 / Yhi)
    setu("d/tau_h_phys_high", T * V["d/tau_h_s_per_unit_high"], "s")
    setd("d/tau_h_paper_formula_low", eta * gp ^ 1.5 / Ylo)
    setd("d/tau_h_paper_formula_high", eta * gp ^ 1.5 / Yhi)
    setd("d/f_max_low", 1 / (C * eta * gp ^ 1.5 / Ylo))
    setd("d/f_max_high", 1 / (C * eta * gp ^ 1.5 / Yhi))
    # Re ~ rho R_out^2 / (eta tau_h) for the R_out = 30 um disk of the paper (it inserts R_out = 30 um)
    R30 = need("pub/hydrogel_diameter") * 1e-6
    # the snaps: tau_h is the sum of the snap times of a cycle; the fastest motion is the snap up,
    # whose own time sets the Reynolds number of the fastest flow
    if ("fig-10/snap_up_time" in V && "fig-10/snap_down_time" in V && T > 0) {
      Tu = V["fig-10/snap_up_time"]; Cu = Tu * (2 / sqrt(3)) / (sqrt(b) * g)
      setd("d/tau_up_sim", Tu); setd("d/tau_down_sim", V["fig-10/snap_down_time"])
      setd("d/tau_down_pct", 100 * V["fig-10/snap_down_time"] / T)
      setu("d/tau_up_phys_low", Cu * eta * gp ^ 1.5 / Ylo, "s"); setu("d/tau_up_phys_high", Cu * eta * gp ^ 1.5 / Yhi, "s")
      setd("d/Re_up_low", rho * R30 ^ 2 / (eta * Cu * eta * gp ^ 1.5 / Ylo)); setd("d/Re_up_high", rho * R30 ^ 2 / (eta * Cu * eta * gp ^ 1.5 / Yhi))
      lo_ = V["d/Re_up_low"] < V["d/Re_up_high"] ? V["d/Re_up_low"] : V["d/Re_up_high"]; hi_ = V["d/Re_up_low"] < V["d/Re_up_high"] ? V["d/Re_up_high"] : V["d/Re_up_low"]
      put("d/Re_up_words", lo_ > 1 ? "above 1 at both ends of the range of $Y_\\mathrm{3D}$" : (hi_ > 1 ? "above 1 at one end of the range of $Y_\\mathrm{3D}$, below at the other" : "below 1 over the whole range of $Y_\\mathrm{3D}$"))
    }
    setd("d/Re_low", rho * R30 ^ 2 / (eta * C * eta * gp ^ 1.5 / Ylo))
    setd("d/Re_high", rho * R30 ^ 2 / (eta * C * eta * gp ^ 1.5 / Yhi))
    lo_ = V["d/Re_low"] < V["d/Re_high"] ? V["d/Re_low"] : V["d/Re_high"]; hi_ = V["d/Re_low"] < V["d/Re_high"] ? V["d/Re_high"] : V["d/Re_low"]
    put("d/Re_words", lo_ > 1 ? "above 1 at both ends of the range of $Y_\\mathrm{3D}$: the low-Reynolds-number assumption of the model fails for these parameters" : (hi_ > 1 ? "above 1 at one end of the range of $Y_\\mathrm{3D}$: the low-Reynolds-number assumption fails there" : "below 1 over the whole range of $Y_\\mathrm{3D}$: the low-Reynolds-number assumption holds"))
    setd("d/Re_R_um", R30 * 1e6)
    setd("d/Re_low_radius", V["d/Re_low"] * (Rum * 1e-6 / R30) ^ 2); setd("d/Re_high_radius", V["d/Re_high"] * (Rum * 1e-6 / R30) ^ 2)
    # low-Re condition tau_h > rho R^2 / eta with tau_h = C b^(3/2) eta (R/h)^3 / Y_3D:
    #   h^3 / R < C b^(3/2) eta^2 / (Y_3D rho); the paper drops the prefactor C b^(3/2)
    setu("d/lowRe_bound", eta ^ 2 / (Ylo * rho) * 1e12, "um^2")
    setd("d/lowRe_bound_ours", C * b ^ 1.5 * eta ^ 2 / (Ylo * rho) * 1e12)
    setd("d/lowRe_prefactor", C * b ^ 1.5)
    setu("d/lowRe_h_max_R30", (eta ^ 2 / (Ylo * rho) * 1e12 * 30) ^ (1 / 3), "um")
    setd("d/lowRe_h_max_R30_ours", (C * b ^ 1.5 * eta ^ 2 / (Ylo * rho) * 1e12 * 30) ^ (1 / 3))
  }
  # ---- comparisons ----
  # counted: the outcome rows only; inputs, the papers own arithmetic, rows that follow from
  # another and alternatives not chosen are shown in their own table
  ncmp = 0; nfail = 0; nin = 0; ninok = 0; outs = ""; ins = ""
  # the n_B -> infinity column: the quantity of make converge for each row (figures/fig-converge/quantities.tsv:
  # its cmp column names the rows, :abs where a row compares the magnitude, :x:KEY where the row is
  # the quantity times the factor KEY). A headline quantity (its column headline yes) is read from
  # converge-headline-results.tsv, which make all builds; the others from converge-results.tsv
  # (make converge), and where that has not run at this quality the cell is a dagger, its reason
  # (cmp/inf/note) said once beside the table.
  while ((getline line < convq) > 0) {
    if (line ~ /^#/ || line ~ /^key\t/) continue
    n = split(line, c, "\t"); if (n < 7 || c[5] == "-" || (c[2] != "-" && c[2] != qual)) continue
    nr_ = split(c[5], RR, ",")
    for (i = 1; i <= nr_; i++) {
      split(RR[i], KA, ":"); CQ[KA[1]] = c[1]; CQH[KA[1]] = (c[6] == "yes"); CQABS[KA[1]] = (KA[2] == "abs"); CQX[KA[1]] = 1
      if (KA[2] == "x") {
        # (the factor comes from the results of a figure: without them the row has no value either)
        if ((KA[3] in V) && isnum(V[KA[3]])) CQX[KA[1]] = V[KA[3]] + 0; else delete CQ[KA[1]]
      }
    }
  }
  close(convq)
  conv_built = ("converge/" "dz_com_per_cycle_bead9_converged") in V
  ndag = 0
  put("fig/converge/built", convfig)
  printf "key\tclass\tours\tours_unit\tours_basis\tpublished\tpub_unit\tpub_basis\tconverged\tsection\tok\n" > rowsfile
  while ((getline line < cmpfile) > 0) {
    if (line ~ /^#/ || line ~ /^key\t/) continue
    n = split(line, c, "\t"); if (n < 11) { if (n > 1) { printf "paper/macros.sh: %s: a row with %d columns, not 11: %s\n", cmpfile, n, c[1] > "/dev/stderr"; bad = 1 } continue }
    key = c[1]; o = c[2]; p = (c[3] ~ /\//) ? c[3] : "pub/" c[3]; kind = c[4]; tol = c[5] + 0
    cls = c[6]; sec = c[7]; ucol = c[8]; conv = c[9]; prm = c[10]
    if (cls !~ /^(input|arith|outcome|follows|alt)$/) { printf "paper/macros.sh: %s: %s: unknown class %s\n", cmpfile, key, cls > "/dev/stderr"; bad = 1; continue }
    if (!(p in V)) { printf "paper/macros.sh: %s: %s: no published value %s\n", cmpfile, key, c[3] > "/dev/stderr"; bad = 1; continue }
    if (!(o in V) || !isnum(V[o])) continue   # that figure is not built: \cmprow{key} will stop the build if used
    ov = V[o] + 0; pv = V[p] + 0
    # the extrapolated value where the quantity converged: the verdict is decided on it
    inf_txt = "--"; at_inf = 0; od = ov
    if (key in CQ) {
      ck = (CQH[key] ? "converge-headline/" : "converge/") CQ[key]
      if (!((ck "_converged") in V)) {
        if (CQH[key]) { printf "paper/macros.sh: %s: no %s_converged in %s/converge-headline-results.tsv (make QUALITY=%s converge-headline)\n", key, CQ[key], data, qual > "/dev/stderr"; bad = 1 }
        if (CQH[key] || conv_built) inf_txt = "--"; else { inf_txt = "$^\\dagger$"; ndag++ }
      }
      else if (V[ck "_converged"] == 1) {
        iv = (V[ck "_inf"] + 0) * CQX[key]; if (CQABS[key]) iv = abs_(iv)
        inf_txt = fmt(sprintf("%.10g", iv)) " $\\pm$ " fmt(sprintf("%.10g", (V[ck "_inf_err"] + 0) * abs_(CQX[key]))); od = iv; at_inf = 1
      } else {
        lv = ""
        for (kk in V) if (index(kk, ck "_") == 1 && substr(kk, length(ck) + 2) ~ /^[0-9]+$/) LV[substr(kk, length(ck) + 2) + 0] = V[kk]
        nl_ = 0; for (lk in LV) LL[++nl_] = lk + 0
        for (i = 1; i <= nl_; i++) for (j = i + 1; j <= nl_; j++) if (LL[j] < LL[i]) { t = LL[i]; LL[i] = LL[j]; LL[j] = t }
        for (i = 1; i <= nl_; i++) {
          lvi = LV[LL[i]]
          if (isnum(lvi)) { lvi = (lvi + 0) * CQX[key]; if (CQABS[key]) lvi = abs_(lvi); lvi = sprintf("%.10g", lvi) }
          lv = lv (i > 1 ? ", " : "") fmt(lvi)
        }
        delete LV; delete LL
        inf_txt = "not converged{\\footnotesize\\newline " lv "}"
        # scattered levels: the least-squares limit and its error, named as such (the verdict stays on the finest mesh)
        if ((ck "_lsq_inf") in V && isnum(V[ck "_lsq_inf"])) {
          iv = (V[ck "_lsq_inf"] + 0) * CQX[key]; if (CQABS[key]) iv = abs_(iv)
          inf_txt = fmt(sprintf("%.10g", iv)) " $\\pm$ " fmt(sprintf("%.10g", (V[ck "_lsq_inf_err"] + 0) * abs_(CQX[key]))) "{\\footnotesize\\newline least squares of " lv "}"
        }
      }
    }
    if (kind == "exact") { ok = (abs_(od - pv) <= 1e-9 * abs_(pv)); tt = "equal" }
    else if (kind == "rel") { ok = (abs_(od - pv) <= tol * abs_(pv)); tt = "$\\pm" (tol * 100) "\\,\\%$" }
    else if (kind == "max") { ok = (od <= pv); tt = "$\\le$ published" }
    else if (kind == "absdiff") { ok = (abs_(od - pv) <= tol); tt = "$\\pm" tol "$" }
    else if (kind == "factor") { ok = (pv != 0 && od / pv >= 1 / tol && od / pv <= tol); tt = "factor " tol }
    else { printf "paper/macros.sh: %s: %s: unknown kind %s\n", cmpfile, key, kind > "/dev/stderr"; bad = 1; continue }
    # the parameters of our run that differ from the papers, named on the row itself
    pd = ""
    if (prm != "-" && prm != "") {
      np_ = split(prm, PP, " ")
      for (i = 1; i <= np_; i++) {
        split(PP[i], KV, "="); hk = "h5/" KV[1]; pk = "pub/" KV[2]
        if (!(hk in V) || !(pk in V)) { printf "paper/macros.sh: %s: %s: no value %s or %s\n", cmpfile, key, hk, pk > "/dev/stderr"; bad = 1; continue }
        if (V[hk] + 0 != V[pk] + 0) pd = pd (pd != "" ? ", " : "") pname(KV[1]) " " fmt(V[hk]) " (paper " fmt(V[pk]) ")"
      }
      pd = (pd == "") ? "parameters as published" : "differs: " pd
    }
    bb = "cmp/" key
    put(bb "/words", c[11] (pd != "" ? "\\newline{\\footnotesize " pd "}" : "")); put(bb "/params", pd == "" ? "--" : pd)
    put(bb "/ours", fmtv(o, V[o])); put(bb "/pub", fmt(V[p]))
    put(bb "/diff", fmt(abs_(ov - pv) <= 1e-9 * abs_(pv) ? "0" : sprintf("%.10g", ov - pv)))
    # (the ratio of a rounding residue to a number says nothing: not printed)
    put(bb "/ratio", pv != 0 && !residue(o, V[o]) ? fmt(sprintf("%.10g", ov / pv)) : "--")
    put(bb "/tol", tt); put(bb "/ok", ok ? "yes" : "\\textbf{no}")
    put(bb "/conv", conv == "-" ? "--" : conv)
    put(bb "/inf", inf_txt); put(bb "/at_inf", at_inf)
    put(bb "/sec", sec == "-" ? "--" : "\\ref{" sec "}")
    OKR[key] = ok; CLS[key] = cls
    ou = (o in U) ? U[o] : ucol; pu = (p in U) ? U[p] : ucol
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%d\n", key, cls, o, nunit(ou), basis(o), p, nunit(pu), basis(p), conv, sec, ok > rowsfile
    if (cls == "outcome") { ncmp++; if (!ok) nfail++; outs = outs "\\cmprowout{" key "}" }
    else { nin++; if (ok) ninok++; ins = ins "\\cmprowin{" key "}{" (cls == "input" ? "input" : cls == "arith" ? "the paper\047s arithmetic" : cls == "follows" ? "follows from another row" : "not chosen") "}" }
  }
  close(cmpfile); close(rowsfile)
  put("cmp/inf/note", ndag ? "  $^\\dagger$: the limit comes from the convergence study of appendix~\\ref{sec:converge}, which the main pipeline does not run for its run time." : "")
  put("cmp/inf/daggers", ndag)
  put("cmp/count", ncmp); put("cmp/failed", nfail); put("cmp/passed", ncmp - nfail)
  put("cmp/outcomes", outs); put("cmp/inputs", ins); put("cmp/inputs_count", nin); put("cmp/inputs_ok", ninok)
  # ---- the summary: each figure and claim of the paper, reproduced yes / upper bound / partly / no ----
  # (paper/summary.tsv: what, the outcome rows or derived 0/1 values that decide it, the features
  # the paper describes for that reading, the place of the paper that makes the claim, the cause)
  # The rule (printed in the report, \ours{verdict/rule}):
  #   yes          every deciding row holds (the published value within its stated tolerance) and
  #                the reading shows every feature the paper describes for it (the same mechanism)
  #   upper bound  every deciding row holds, but the reading lacks a feature the paper describes
  #                (e.g. the growth phase after the snap): not a reproduction
  #   partly       some deciding rows hold;  no: none holds
  # A deciding value !d/NAME holds when d/NAME is 0 (a claim of an absence). Every row
  # names the place of the paper that makes its claim; a row without one is refused, not scored.
  put("verdict/rule", "\\emph{yes}: every row that decides the claim holds (the published value within its stated tolerance) and our reading shows every feature the paper describes for it (the same mechanism); \\emph{upper bound}: the rows hold but the reading lacks a feature the paper describes (such as the growth phase after the snap), so it is not a reproduction; \\emph{partly}: some of the rows hold; \\emph{no}: none holds.  Each verdict scores a claim the paper makes, at the place of the paper it names; where the paper\047s claim is an absence (no genuine hysteresis of the free disk), the verdict scores that absence")
  sm = ""; nyes = 0; npart = 0; nno = 0; nub = 0
  printf "what\tclaim\tverdict\tdeciding_held\tdeciding\tfeatures_held\tfeatures\n" > verdfile
  while ((getline line < sumfile) > 0) {
    if (line ~ /^#/ || line ~ /^what\t/) continue
    n = split(line, c, "\t"); if (n < 6) { if (n > 1) { printf "paper/macros.sh: %s: a row with %d columns, not 6: %s\n", sumfile, n, c[1] > "/dev/stderr"; bad = 1 } continue }
    if (c[4] == "" || c[4] == "-" || tolower(c[4]) ~ /^(none|not claimed)$/) {
      printf "paper/macros.sh: %s: %s: names no claim of the paper (its place in the paper): not scored\n", sumfile, c[1] > "/dev/stderr"; bad = 1; continue
    }
    good = 0; tot = 0; fgood = 0; ftot = 0
    if (c[2] == "-") verdict = "illustration"
    else {
      nk = split(c[2], KK, " ")
      for (i = 1; i <= nk; i++) {
        neg = (KK[i] ~ /^!/); kk = neg ? substr(KK[i], 2) : KK[i]
        if (kk ~ /^d\//) { if (!(kk in V)) { printf "paper/macros.sh: %s: no value %s\n", sumfile, kk > "/dev/stderr"; bad = 1; continue }; tot++; if ((V[kk] + 0 != 0) != neg) good++ }
        else if (neg) { printf "paper/macros.sh: %s: %s: only a derived value d/NAME can be negated\n", sumfile, KK[i] > "/dev/stderr"; bad = 1 }
        else if (kk in OKR) { if (CLS[kk] != "outcome") { printf "paper/macros.sh: %s: %s is not an outcome row\n", sumfile, kk > "/dev/stderr"; bad = 1 }; tot++; if (OKR[kk]) good++ }
        else { printf "paper/macros.sh: %s: no comparison row %s\n", sumfile, kk > "/dev/stderr"; bad = 1 }
      }
      if (c[3] != "-" && c[3] != "") {
        nf = split(c[3], FF, " ")
        for (i = 1; i <= nf; i++) {
          if (FF[i] !~ /^d\// || !(FF[i] in V)) { printf "paper/macros.sh: %s: no feature value %s\n", sumfile, FF[i] > "/dev/stderr"; bad = 1; continue }
          ftot++; if (V[FF[i]] + 0) fgood++
        }
      }
      verdict = (tot && good == tot) ? (fgood == ftot ? "yes" : "upper bound") : (good ? "partly" : "no")
    }
    if (verdict == "yes") nyes++; else if (verdict == "upper bound") nub++; else if (verdict == "partly") npart++; else if (verdict == "no") nno++
    # the claims of each verdict, for the findings box of page 1
    if (verdict != "illustration") VL[verdict] = VL[verdict] (VL[verdict] == "" ? "" : "; ") c[1]
    printf "%s\t%s\t%s\t%d\t%d\t%d\t%d\n", c[1], c[4], verdict, good, tot, fgood, ftot > verdfile
    sm = sm c[1] " & " (verdict == "no" ? "\\textbf{no}" : verdict) " & " (verdict == "yes" || verdict == "illustration" ? "--" : c[5]) " & " c[4] " & \\ref{" c[6] "} \\\\ "
  }
  close(sumfile); close(verdfile)
  put("sum/yes/list", VL["yes"] == "" ? "none" : VL["yes"]); put("sum/no/list", VL["no"] == "" ? "none" : VL["no"])
  put("sum/partly/list", VL["partly"] == "" ? "none" : VL["partly"]); put("sum/upper/list", VL["upper bound"] == "" ? "none" : VL["upper bound"])
  put("tab/summary", sm); put("sum/yes", nyes); put("sum/upper", nub); put("sum/partly", npart); put("sum/no", nno)
  # ---- tables ----
  while ((getline line < tabs) > 0) { n = split(line, c, "\t"); table(c[1], c[2], c[3], n >= 4 && c[4] == "long") }
  # every run: file, code version, quality, threads, wall time, date
  nr = 0; for (k in V) if (k ~ /^h5\/[^\/]+\/version$/) { r = k; sub(/^h5\//, "", r); sub(/\/version$/, "", r); RUN[++nr] = r }
  for (i = 1; i <= nr; i++) for (j = i + 1; j <= nr; j++) if (RUN[j] < RUN[i]) { t = RUN[i]; RUN[i] = RUN[j]; RUN[j] = t }
  out = ""
  for (i = 1; i <= nr; i++) {
    r = "h5/" RUN[i] "/"
    out = out "\\texttt{" tex(RUN[i]) ".h5} & \\texttt{" tex(V[r "version"]) "} & " tex(V[r "quality"]) " & " fmt(V[r "threads"]) " & " \
      fmt(V[r "wall_time_s"]) " & " tex(V[r "created"]) " \\\\ "
  }
  put("tab/runs", out); put("tab/runs/count", nr)
  # the published values, in the order of data/published.tsv, with their place in the paper
  out = ""; np = 0
  while ((getline line < "data/published.tsv") > 0) {
    if (line ~ /^#/ || line ~ /^name\t/) continue
    n = split(line, c, "\t"); if (n < 4) continue
    src = c[4]
    # the paper labels in words: the figure numbers of its text
    gsub(/fig:energyplot/, "fig. 5", src); gsub(/fig:energies_fixedFrame/, "fig. 8", src); gsub(/fig:sphere_mesh/, "fig. 9", src)
    gsub(/fig:swimming_distance/, "fig. 10", src); gsub(/fig:zcom_deltaz/, "fig. 11", src); gsub(/fig:streamplots_combined/, "fig. 14", src)
    gsub(/tbl:gamma/, "table 1", src); gsub(/eq\. alphace/, "the equation of alpha_c,e", src); gsub(/eq\. zcom/, "the (dz)^3 law", src)
    gsub(/eq\. tauh/, "the equation of tau_h", src)
    out = out "\\texttt{" tex(c[1]) "} & " fmt(c[2]) " & " utex(c[3]) " & " tex(src) " \\\\ "; np++
  }
  close("data/published.tsv")
  put("tab/published", out); put("tab/published/count", np)
  # the figure list for the report
  n = split(figs, F, " "); s = ""; for (i = 1; i <= n; i++) s = s (i > 1 ? "," : "") F[i]
  printf "\\def\\sdfiglist{%s}\n", s
  if (bad) exit 1
}' "$vals" > "$tmp/out.tex"
rowsout=${SD_ROWS_OUT:-paper/$q/compare-rows.tsv}
cp "$rows" "$rowsout.tmp" && mv "$rowsout.tmp" "$rowsout"
verdout=${SD_VERDICTS_OUT:-paper/$q/verdict-rows.tsv}
cp "$verd" "$verdout.tmp" && mv "$verdout.tmp" "$verdout"
{
  echo "% generated by paper/macros.sh $q \"$figs\" -- do not edit"
  echo "\\def\\sdquality{$q}"
  cat "$tmp/out.tex"
}
