#!/usr/bin/env bash
# make converge: the compared quantities at four resolutions each, and their n_B -> infinity limits.
# Usage: figures/fig-converge/converge.sh QUALITY [JOBS [SET]]
#   SET all (the default, make converge): every quantity of figures/fig-converge/quantities.tsv and
#   every row of runs.tsv; SET headline (make all): only the quantities whose column headline is yes,
#   and only the runs they are computed from.
#   Runs those runs at each level of QUALITY (JOBS at a time, one thread each; default 2), into
#   data/QUALITY/converge/RUN-LEVEL.h5 (both sets share these files; an output newer than the program,
#   its scene and the tables is kept: a second make converge reruns only what changed, and make
#   converge reuses the headline set's runs). A run that fails leaves RUN-LEVEL.h5.failed with its
#   message: its quantities have no value at that level.
#   Then computes each quantity at each level (data/QUALITY/converge.tsv: key, level, value) and
#   extrapolates it (extrapolate.awk) into data/QUALITY/converge-results.tsv, with the report's table
#   data/QUALITY/converge-table.tsv; the headline set writes converge-headline.tsv,
#   converge-headline-results.tsv and converge-headline-table.tsv instead.
set -uo pipefail
cd "$(dirname "$0")/../.."
q=${1:?usage: converge.sh QUALITY [JOBS [SET]]}
jobs=${2:-2}
set_=${3:-all}
case $q in draft|paper) ;; *) echo "converge.sh: quality must be draft or paper, not '$q'" >&2; exit 2 ;; esac
case $set_ in all) base=converge ;; headline) base=converge-headline ;; *) echo "converge.sh: the set must be all or headline, not '$set_'" >&2; exit 2 ;; esac
here=figures/fig-converge
bin=${SD_BIN:-bin/snapdisk}
dir=data/$q/converge
mkdir -p "$dir"
col=$([ "$q" = draft ] && echo 4 || echo 5)
# the quantities of the set at this quality (quantities.tsv without its comments and header), and
# the runs they are computed from
quants=$(grep -v '^#' $here/quantities.tsv | tail -n +2 | awk -F'\t' -v q="$q" -v s="$set_" '($2 == "-" || $2 == q) && (s == "all" || $6 == "yes")')
wanted=" $(cut -f3 <<< "$quants" | tr ' ' '\n' | sort -u | tr '\n' ' ')"

# ---- the runs ----
joblist=$(mktemp)
trap 'rm -f "$joblist"' EXIT
while IFS=$'\t' read -r run scene res dl pl set; do
  levels=$([ "$q" = draft ] && echo "$dl" || echo "$pl")
  [ "$levels" = - ] && continue
  [ "$set_" = all ] || [[ $wanted == *" $run "* ]] || continue
  [ -f "$scene" ] || { echo "converge.sh: $here/runs.tsv: run $run: no scene $scene" >&2; exit 2; }
  # overrides written as Make text (fig 11's $(call FIG11_SET,H)): expanded by make with the Makefile
  deps=("$bin" "$scene" "$here/runs.tsv")
  if [[ $set == *'$('* ]]; then
    set=$(MAKEFLAGS= make -s --no-print-directory QUALITY="$q" --eval "sd-converge-expand: ; @echo $set" sd-converge-expand) || { echo "converge.sh: run $run: cannot expand its overrides" >&2; exit 2; }
    deps+=(figures/figures.mk data/published.tsv)
  fi
  for l in $levels; do
    out=$dir/$run-$l.h5
    fresh=1
    for dep in "${deps[@]}"; do
      [ -f "$out" ] && [ "$out" -nt "$dep" ] || { [ -f "$out.failed" ] && [ "$out.failed" -nt "$dep" ]; } || fresh=0
    done
    [ $fresh = 1 ] && continue
    rm -f "$out" "$out.failed"
    # shellcheck disable=SC2059
    printf '%s\t%s\t%s\n' "$out" "$scene" "--set $(printf "$res" "$l") $([ "$set" = - ] || echo "$set")" >> "$joblist"
  done
done < <(grep -v '^#' $here/runs.tsv | tail -n +2)
n=$(wc -l < "$joblist")
echo "converge.sh: $q, $set_: $n runs to do, $jobs at a time (outputs in $dir)"
run_one() {
  IFS=$'\t' read -r out scene over <<< "$1"
  local t0=$SECONDS
  # shellcheck disable=SC2086
  if "$bin" run "$scene" -o "$out" --quality "$Q" --threads 1 --quiet $over 2> "$out.log"; then
    echo "converge.sh: $out ($((SECONDS - t0)) s)"
  else
    tail -n 1 "$out.log" > "$out.failed"
    echo "converge.sh: $out failed ($((SECONDS - t0)) s): $(cat "$out.failed")"
  fi
}
export -f run_one
export Q=$q bin
tr '\n' '\0' < "$joblist" | xargs -0 -r -P "$jobs" -I{} bash -c 'run_one "$1"' _ {}

# ---- the quantities at each level ----
vals=data/$q/$base.tsv
{
  printf '# key\tlevel\tvalue\truns_with_a_reading\n'
  while IFS=$'\t' read -r key qual runs how cmp hl words; do
    first=${runs%% *}
    levels=$(awk -F'\t' -v r="$first" -v c=$col '!/^#/ && $1 == r {print $c}' $here/runs.tsv)
    for l in $levels; do
      # every run's results at this level, and the root attributes @KEY that HOW names, as
      # "run<TAB>name<TAB>value" lines (an attribute as written, a list "400, 600" as it is)
      for r in $runs; do
        f=$dir/$r-$l.h5
        if [ -f "$f" ]; then
          "$bin" results "$f" | awk -F'\t' -v r="$r" '{printf "%s\t%s\t%s\n", r, $1, $2}'
          for a in $(tr ':' '\n' <<< "$how" | grep '^@'); do
            printf '%s\t%s\t%s\n' "$r" "$a" "$(h5dump -m %.17g -a "/${a#@}" "$f" | awk '/\(0\)/ {v = $0; sub(/^ *\(0\): /, "", v); gsub(/"/, "", v); print v; exit}')"
          done
        else printf '%s\tnone\tnan\n' "$r"; fi
      done | awk -F'\t' -v how="$how" -v key="$key" -v l="$l" -v nruns="$(wc -w <<< "$runs")" '
        function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
        # the largest number of a list "400, 600, 8000" (or of one number)
        function largest(s,   n, L, i, m) { n = split(s, L, /, */); m = L[1] + 0; for (i = 2; i <= n; i++) if (L[i] + 0 > m) m = L[i] + 0; return m }
        { V[$1 SUBSEP $2] = $3; R[$1] = 1 }
        END {
          split(how, h, ":"); v = "nan"; got = 0
          if (h[1] == "value" || h[1] == "pref") {
            name = h[1] == "value" ? h[2] : h[3]
            for (r in R) if ((r SUBSEP name) in V && isnum(V[r SUBSEP name])) { v = V[r SUBSEP name] + 0; G = largest(V[r SUBSEP h[2]]); got = 1 }
            if (got && h[1] == "pref") v = (v - 1) * G
          } else if (h[1] == "diff") {
            for (r in R) if ((r SUBSEP h[2]) in V && (r SUBSEP h[3]) in V && isnum(V[r SUBSEP h[2]]) && isnum(V[r SUBSEP h[3]])) { v = V[r SUBSEP h[2]] - V[r SUBSEP h[3]]; got = 1 }
          } else if (h[1] == "fit3" || h[1] == "afit3") {
            sxy = 0; sxx = 0
            for (r in R) {
              xv = V[r SUBSEP h[2]]; yv = V[r SUBSEP h[3]]
              if (!isnum(xv) || !isnum(yv)) continue
              yv = h[1] == "fit3" ? -yv : (yv < 0 ? -yv : yv)
              sxy += xv ^ 3 * yv; sxx += xv ^ 6; got++
            }
            if (got) v = sxy / sxx
          }
          printf "%s\t%s\t%s\t%d\n", key, l, (got ? sprintf("%.12g", v) : "nan"), (h[1] ~ /fit3/ ? got : nruns * got)
        }'
    done
  done <<< "$quants"
} > "$vals.tmp" && mv "$vals.tmp" "$vals"
res=data/$q/$base-results.tsv tab=data/$q/$base-table.tsv
awk -F'\t' -f $here/extrapolate.awk "$vals" > "$res.tmp" && mv "$res.tmp" "$res"
# the report's table: a row per quantity in words (its levels' values, the order, the limit or why not;
# a value that does not exist, nan in the results, as --)
awk -F'\t' -v q="$q" 'function nn(x) { return x == "nan" || x == "" ? "--" : x }
  FNR == 1 { file++ }
  file == 1 && !/^#/ && NF >= 3 { if (!($1 in N)) K[++nk] = $1; N[$1]++; L[$1, N[$1]] = $2; F[$1, N[$1]] = $3 }
  file == 2 { R[$1] = $2; W[$1] = $4 }
  file == 3 && !/^#/ && ($2 == "-" || $2 == q) { WD[$1] = $7 }
  END {
    printf "# quantity\tlevels\tcoarsest\t\t\tfinest\tspread\torder\tlimit\terror\tconverged\n"
    for (j = 1; j <= nk; j++) {
      k = K[j]; lv = ""; for (i = 1; i <= N[k]; i++) lv = lv (i > 1 ? " " : "") L[k, i]
      printf "%s\t%s", (k in WD ? WD[k] : k), lv
      for (i = 1; i <= N[k]; i++) printf "\t%s", nn(F[k, i])
      c = R[k "_converged"] == 1
      # not converged by Richardson: the least-squares limit for scattered levels in its place, named
      l = !c && R[k "_lsq_inf"] != "" && R[k "_lsq_inf"] != "nan"
      printf "\t%s\t%s\t%s\t%s\t%s\n", nn(R[k "_spread"]), c ? nn(R[k "_order"]) : (l ? R[k "_lsq_order"] : "--"), \
        c ? R[k "_inf"] : (l ? R[k "_lsq_inf"] : ""), c ? R[k "_inf_err"] : (l ? R[k "_lsq_inf_err"] : ""), \
        c ? "yes" : W[k "_converged"] (l ? "; the order, limit and error of a least-squares fit over all levels" : "")
    }
  }' "$vals" "$res" $here/quantities.tsv > "$tab.tmp" && mv "$tab.tmp" "$tab"
nc=$(awk -F'\t' '$1 ~ /_converged$/ && $2 == 1' "$res" | wc -l)
nq=$(awk -F'\t' '$1 ~ /_converged$/' "$res" | wc -l)
echo "converge.sh: $q, $set_: $nq quantities, $nc converged ($res)"
