#!/usr/bin/env bash
# The golden check for changes that must not change results (make golden REF=COMMIT): builds
# bin/snapdisk of REF (default HEAD) in a temporary worktree, runs every draft run of
# tests/regress/machine/runs.tsv with it and with this tree's bin/snapdisk (one thread, the same OpenBLAS
# kernels, each tree's own scene files), and compares the outputs: every dataset and every
# attribute with h5diff, all but the root attributes that record the run rather than the result
# (wall_time_s, created, version, blas_core, blas_core_source, and those of the build and the
# machine: openblas_version, openblas_config, gsl_version, hdf5_version, libconfig_version,
# compiler, cflags, cpu_model) and the results that are wall
# times (/results/wall_*). The last line reads
# "golden: N identical, M differ". The runs: those of tests/regress/machine/runs.tsv and
# tests/regress/golden-runs.tsv (the protocols the machine check leaves out); SD_GOLDEN_RUNS names
# another table instead. SD_GOLDEN_NEW_RESULTS: a regular expression (extended, matched against the
# whole name) of results that this tree adds: a /results/NAME it matches that REF's output does not
# have is left out of both comparisons (its dataset and its attributes), e.g.
# SD_GOLDEN_NEW_RESULTS='outcome|outcome_message'; a result REF writes too is compared as ever.
set -uo pipefail
cd "$(dirname "$0")/../.."
ref=${1:-HEAD}
top=$(pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sd_golden.XXXXXX")
cleanup() { git -C "$top" worktree remove --force "$tmp/ref" > /dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
git worktree add --detach -q "$tmp/ref" "$ref" || { echo "golden: cannot check out $ref"; echo "golden: 0 identical, 1 differ"; exit 1; }
(cd "$tmp/ref" && make -s bin/snapdisk > "$tmp/build.log" 2>&1) || { tail -5 "$tmp/build.log"; echo "golden: $ref does not build"; echo "golden: 0 identical, 1 differ"; exit 1; }
make -s bin/snapdisk > /dev/null || { echo "golden: this tree does not build"; exit 1; }
volatile='wall_time_s|created|version|blas_core|blas_core_source|openblas_version|openblas_config|gsl_version|hdf5_version|libconfig_version|compiler|cflags|cpu_model'
# SD_GOLDEN_IGNORE: a regular expression of further root attributes to leave out, e.g. the scene
# keys that this tree adds and REF does not write
[ -n "${SD_GOLDEN_IGNORE:-}" ] && volatile="$volatile|$SD_GOLDEN_IGNORE"
# the attributes of every object but the volatile root ones, as text; $2: a regular expression of
# /results datasets left out whole ("": none)
attrs() { h5dump -A "$1" | awk -v vol="^($volatile)\$" -v newres="${2:-}" '
  /^ *GROUP "/ {inres = $0 ~ /^ *GROUP "results" \{/}
  newres != "" && inres && /^ *DATASET "/ {match($0, /"[^"]*"/); n = substr($0, RSTART + 1, RLENGTH - 2)
    if (n ~ ("^(" newres ")$")) {drop = 1; ddepth = 0}}
  drop { if ($0 ~ /\{/) ddepth++; if ($0 ~ /\}/) { ddepth--; if (ddepth <= 0) drop = 0 } next }
  /^ *GROUP "\/" \{/ {root = 1} /^ *(GROUP|DATASET) "/ && !/"\/"/ {root = 0}
  /^ *ATTRIBUTE "/ {match($0, /"[^"]*"/); n = substr($0, RSTART + 1, RLENGTH - 2); skip = root && n ~ vol; depth = 0}
  skip { if ($0 ~ /\{/) depth++; if ($0 ~ /\}/) { depth--; if (depth <= 0) skip = 0 } next }
  { sub(/^HDF5 ".*" \{/, "HDF5 {"); print }'; }
same=0; differ=0
while IFS=$'\t' read -r tag scene over; do
  [[ -z "$tag" || "$tag" == \#* ]] && continue
  for side in ref new; do
    dir=$top; [ $side = ref ] && dir=$tmp/ref
    # shellcheck disable=SC2086
    (cd "$dir" && OMP_NUM_THREADS=1 ./bin/snapdisk run "$scene" -o "$tmp/$tag.$side.h5" --quality draft --threads 1 --quiet $over) > "$tmp/$tag.$side.log" 2>&1 ||
      echo "golden: $tag: the $side run failed: $(tail -n 1 "$tmp/$tag.$side.log")"
  done
  if [ ! -f "$tmp/$tag.ref.h5" ] || [ ! -f "$tmp/$tag.new.h5" ]; then differ=$((differ + 1)); continue; fi
  ex=()
  for w in $(h5ls "$tmp/$tag.new.h5/results" 2>/dev/null | awk '$1 ~ /^wall_/ {print $1}'); do ex+=(--exclude-path "/results/$w"); done
  newonly=""
  if [ -n "${SD_GOLDEN_NEW_RESULTS:-}" ]; then
    for w in $(h5ls "$tmp/$tag.new.h5/results" 2>/dev/null | awk '{print $1}' | grep -E "^(${SD_GOLDEN_NEW_RESULTS})\$"); do
      h5ls "$tmp/$tag.ref.h5/results/$w" > /dev/null 2>&1 && continue
      ex+=(--exclude-path "/results/$w"); newonly="${newonly:+$newonly|}$w"
    done
  fi
  if h5diff --exclude-attribute / "${ex[@]}" "$tmp/$tag.ref.h5" "$tmp/$tag.new.h5" > "$tmp/d.txt" 2>&1 &&
     diff <(attrs "$tmp/$tag.ref.h5") <(attrs "$tmp/$tag.new.h5" "$newonly") > "$tmp/a.txt"; then
    same=$((same + 1))
  else
    differ=$((differ + 1))
    echo "golden: $tag differs from $ref: $(cat "$tmp/d.txt" "$tmp/a.txt" | grep -v '^ *$' | head -6 | cut -c1-200 | tr '\n' ' ')"
  fi
done < <(if [ -n "${SD_GOLDEN_RUNS:-}" ]; then cat "$SD_GOLDEN_RUNS"; else cat tests/regress/machine/runs.tsv tests/regress/golden-runs.tsv; fi)
echo "golden: $same identical, $differ differ (against $ref)"
[ "$differ" -eq 0 ]
