#!/usr/bin/env bash
# The repository stands on its own: a user has a clone and nothing beside it.
#
#   references  no tracked text file (src figures tests docs data paper README.md Makefile *.mk env
#               .ci) refers to what lies outside the repository: the design notes beside it (the
#               sibling folder `shared`, its files of open points and of machine measurements, by
#               name), an absolute path into this machine's work folder, or a relative path whose
#               `..` segments climb above the top. A relative path is taken from the file's own
#               folder in Markdown, C and TeX files (links, includes, inputs) and from the top
#               elsewhere (make and the scripts run there); a path that starts with `/` or follows
#               an expansion (`$(dirname "$0")/..`) is not resolved.
#   links       every Markdown link of README.md and docs/*.md resolves: a relative link names a
#               tracked file or folder, or a build output (a path matching a target the Makefile or
#               a *.mk file writes, figures/D/$(QUALITY)/NAME with `$(QUALITY)` read as paper or
#               draft and any other make variable as a wildcard, in a figure folder figures/D that
#               the repository holds); a `#fragment` into a Markdown file names one of its headings
#               under GitHub's rule (the heading's text lowercased, code-span backticks and link
#               targets dropped, punctuation removed but for `-` and `_`, each space a `-`, a
#               repeated heading suffixed -1, -2, ...) or an <a id="..."> in it. Non-ASCII bytes are
#               kept as letters (not lowercased), except the dashes, quotes, dots, arrows and operators listed in
#               SC_UPUNCT below, which GitHub removes too.
#   layout      every src/**/*.c and *.h is listed in docs/layout.md (a table row `file` under the
#               heading of its folder, or its path src/... in the text), and every file listed
#               there exists.
# Each of the three also runs on a small fake tree (tests/regress/selfcontained-fixtures/: one
# outside reference of each kind, filled into a copy of notes.sh.in at run time, one broken link, one broken anchor, a missing and an unlisted
# source file) and must find exactly what it holds; that folder is left out of the real scan.
# Last line: "selfcontained: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
FIXTURES=tests/regress/selfcontained-fixtures
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
np=0; nf=0
ok() { np=$((np + 1)); echo "selfcontained: ok   $*"; }
bad() { nf=$((nf + 1)); echo "selfcontained: FAIL $*"; }

# the names that point outside, composed so that this file does not contain them
export SC_SHARED="..""/shared" SC_OPEN="AMBIG""UITIES" SC_PERF="PERFOR""MANCE.md" SC_WORK="/wo""rk/"
# ASCII punctuation GitHub's anchors drop (all but - and _), and the non-ASCII punctuation we know of
export SC_PUNCT='!"#$%&'"'"'()*+,./:;<=>?@[\]^`{|}~'
export SC_UPUNCT='– — ‐ ‑ ‒ ― ‘ ’ “ ” … · • × ÷ → ← ↔ ⇒ ≤ ≥ ≈ ≠ ∝ − ± « » ¡ ¿ § ¶ ° ′ ″'

# ---- references: FILE... (relative to the working directory) -> "file:line: what"
outside_refs() {
  [ $# -gt 0 ] || return 0
  LC_ALL=C awk '
    function rep(w) { printf "%s:%d: %s\n", FILENAME, FNR, w }
    FNR == 1 { d = FILENAME; nd = gsub(/\//, "/", d); base = (FILENAME ~ /\.(md|c|h|tex)$/) ? nd : 0 }
    {
      line = $0
      if (index(line, ENVIRON["SC_SHARED"])) rep("the folder beside the repository: " ENVIRON["SC_SHARED"])
      if (index(line, ENVIRON["SC_OPEN"])) rep("the design notes of open points: " ENVIRON["SC_OPEN"])
      if (index(line, ENVIRON["SC_PERF"])) rep("the design notes of the machine: " ENVIRON["SC_PERF"])
      w = line
      while ((i = index(w, ENVIRON["SC_WORK"])) > 0) {
        pre = i > 1 ? substr(w, i - 1, 1) : ""; nxt = substr(w, i + length(ENVIRON["SC_WORK"]), 1)
        if (pre !~ /[A-Za-z0-9_.-]/ && nxt ~ /[A-Za-z0-9_.]/) { rep("an absolute path into this machine'"'"'s work folder"); break }
        w = substr(w, i + 1)
      }
      t = line; gsub(/[^A-Za-z0-9_.\/@+~-]/, " ", t)
      n = split(t, T, " ")
      for (i = 1; i <= n; i++) {
        tok = T[i]
        if (tok !~ /\// || tok ~ /^\// || tok !~ /(^|\/)\.\.(\/|$)/) continue
        k = split(tok, S, "/"); dep = base; out = 0
        for (j = 1; j <= k; j++) {
          if (S[j] == "..") { if (--dep < 0) { out = 1; break } }
          else if (S[j] != "." && S[j] != "") dep++
        }
        if (out) rep("climbs out of the repository: " tok)
      }
    }' "$@"
}

# ---- links: the anchors of Markdown files: FILE... -> "file<TAB>anchor"
anchors() {
  [ $# -gt 0 ] || return 0
  LC_ALL=C awk '
    function slug(h,   s, i, c, n, U) {
      gsub(/\]\([^)]*\)/, "]", h)
      h = tolower(h)
      n = split(ENVIRON["SC_UPUNCT"], U, " "); for (i = 1; i <= n; i++) gsub(U[i], "", h)
      s = ""
      for (i = 1; i <= length(h); i++) { c = substr(h, i, 1); if (!index(ENVIRON["SC_PUNCT"], c)) s = s (c == " " ? "-" : c) }
      return s
    }
    FNR == 1 { fence = 0; split("", C) }
    /^ *(```|~~~)/ { fence = !fence; next }
    fence { next }
    /^ *#+([ \t]|$)/ {
      h = $0; sub(/^ *#+[ \t]*/, "", h); sub(/[ \t]+#+[ \t]*$/, "", h); sub(/[ \t]+$/, "", h)
      s = slug(h); n = C[s]++; print FILENAME "\t" (n ? s "-" n : s)
    }
    {
      r = $0
      while (match(r, /<a (id|name)="[^"]*"/)) { a = substr(r, RSTART, RLENGTH); sub(/^[^"]*"/, "", a); sub(/"$/, "", a); print FILENAME "\t" a; r = substr(r, RSTART + RLENGTH) }
    }' "$@"
}

# the paths the Make files write, as awk regexes: MAKEFILE... -> lines
build_outputs() {
  [ $# -gt 0 ] || return 0
  grep -ho 'figures/[A-Za-z0-9_$().-]*/$(QUALITY)/[A-Za-z0-9_$().-]*' "$@" | sort -u |
    sed -e 's/\./\\./g' -e 's/\$(QUALITY)/(paper|draft)/g' -e 's/\$([^)]*)/[^\/]*/g' -e 's/^/^/' -e 's/$/$/'
}

# the files of a tree: ROOT -> paths relative to ROOT (the repository: what git tracks or would, but
# the fixtures; a fixture: every file)
tree_files() {
  if [ "$1" = . ]; then
    { git ls-files -co --exclude-standard 2> /dev/null ||
      find . -type f -not -path './.git/*' -not -path './build/*' -not -path './bin/*' | sed 's|^\./||' | sort; } | grep -v "^$FIXTURES/"
  else (cd "$1" && find . -type f | sed 's|^\./||' | sort); fi
}

# links of the Markdown files: ROOT FILE... (relative to ROOT) -> "file:line: what"; the count of
# links checked on the last line, "checked N"
broken_links() {
  local root=$1; shift
  tree_files "$root" > "$tmp/known"
  (cd "$root" && build_outputs $(grep -E '(^|/)Makefile$|\.mk$' "$tmp/known")) > "$tmp/outs"
  (cd "$root" && anchors $(grep '\.md$' "$tmp/known")) > "$tmp/anchors"
  (cd "$root" && LC_ALL=C awk -v known="$tmp/known" -v outs="$tmp/outs" -v anch="$tmp/anchors" '
    function norm(p,   k, S, i, n, R, o) {
      k = split(p, S, "/"); n = 0
      for (i = 1; i <= k; i++) {
        if (S[i] == "" || S[i] == ".") continue
        if (S[i] == "..") { if (n == 0) return ""; n--; continue }
        R[++n] = S[i]
      }
      o = ""; for (i = 1; i <= n; i++) o = o (i > 1 ? "/" : "") R[i]
      return o
    }
    function built(p,   i, d) {
      d = p; if (!sub(/^figures\//, "", d) || !sub(/\/.*/, "", d) || !(("figures/" d) in D)) return 0
      for (i = 1; i <= no; i++) if (p ~ O[i]) return 1
      return 0
    }
    function check(t,   path, frag, i, dir, tgt) {
      sub(/^</, "", t); sub(/>$/, "", t); sub(/[ \t].*/, "", t)
      if (t == "" || t ~ /^[A-Za-z][A-Za-z0-9+.-]*:/) return
      nlinks++
      i = index(t, "#"); path = i ? substr(t, 1, i - 1) : t; frag = i ? substr(t, i + 1) : ""
      dir = FILENAME; if (!sub(/\/[^\/]*$/, "", dir)) dir = ""
      if (path == "") tgt = FILENAME
      else {
        tgt = norm((dir == "" ? "" : dir "/") path)
        if (tgt == "") { printf "%s:%d: %s: leaves the repository\n", FILENAME, FNR, t; return }
        if (!(tgt in F) && !(tgt in D) && !built(tgt)) { printf "%s:%d: %s: no such file in the repository, nor a build output\n", FILENAME, FNR, t; return }
      }
      if (frag != "" && tgt ~ /\.md$/ && !((tgt "\t" frag) in A)) printf "%s:%d: %s: no heading #%s in %s\n", FILENAME, FNR, t, frag, tgt
    }
    BEGIN {
      while ((getline l < known) > 0) { F[l] = 1; p = l; while (sub(/\/[^\/]*$/, "", p)) D[p] = 1 }
      while ((getline l < outs) > 0) O[++no] = l
      while ((getline l < anch) > 0) A[l] = 1
    }
    FNR == 1 { fence = 0 }
    /^ *(```|~~~)/ { fence = !fence; next }
    fence { next }
    {
      s = $0; gsub(/`[^`]*`/, "x", s)
      if (match(s, /^ *\[[^]]*\]: */)) { check(substr(s, RSTART + RLENGTH)); next }
      while (match(s, /\]\([^)]*\)/)) { t = substr(s, RSTART + 2, RLENGTH - 3); s = substr(s, RSTART + RLENGTH); check(t) }
    }
    END { print "checked " nlinks + 0 }' "$@")
}

# ---- layout: ROOT -> "what" per source file missing from docs/layout.md or listed but absent
layout_mismatch() {
  local root=$1
  (cd "$root" && find src -name '*.[ch]' -type f 2> /dev/null | sort) > "$tmp/src"
  (cd "$root" && LC_ALL=C awk '
    /^#+ *src\/[a-z_]+/ { d = $0; sub(/^#+ *src\//, "", d); sub(/[^a-z_].*/, "", d); dir = "src/" d; next }
    /^#/ { dir = "" }
    dir != "" && match($0, /^\| *`[^`]+\.[ch]` *\|/) { f = substr($0, RSTART, RLENGTH); sub(/^\| *`/, "", f); sub(/` *\|$/, "", f); print dir "/" f }
    { s = $0; while (match(s, /`src\/[A-Za-z0-9_\/.-]+\.[ch]`/)) { print substr(s, RSTART + 1, RLENGTH - 2); s = substr(s, RSTART + RLENGTH) } }
  ' docs/layout.md 2> /dev/null | sort -u) > "$tmp/listed"
  comm -23 "$tmp/src" "$tmp/listed" | sed 's/$/: not listed in docs\/layout.md/'
  comm -13 "$tmp/src" "$tmp/listed" | sed 's/$/: listed in docs\/layout.md, but there is no such file/'
}

# ---- the fixtures: each check must find exactly what the fake tree holds
# (a copy in $tmp, its notes.sh made from notes.sh.in with the outside names filled in, so that no
# tracked file holds them)
fx=$tmp/fixture
if [ -d "$FIXTURES" ] && cp -r "$FIXTURES" "$fx" && rm -f "$fx/notes.sh.in" &&
   sed -e "s|@SHARED@|$SC_SHARED|; s|@OPEN@|$SC_OPEN|; s|@PERF@|$SC_PERF|; s|@WORK@|$SC_WORK|" "$FIXTURES/notes.sh.in" > "$fx/notes.sh"; then
  list=$(tree_files "$fx")
  r=$(cd "$fx" && outside_refs $list)
  want="notes.sh:3 notes.sh:4 notes.sh:5 notes.sh:6 notes.sh:7 docs/guide.md:3"
  got=$(echo "$r" | sed -n 's/^\([^:]*:[0-9]*\):.*/\1/p' | sort -u | tr '\n' ' ' | sed 's/ $//')
  [ "$got" = "$(echo $want | tr ' ' '\n' | sort | tr '\n' ' ' | sed 's/ $//')" ] &&
    ok "references: the fixture's six outside references are found, its three paths inside are not" ||
    bad "references: on the fixture, expected $want, got: $got$(echo; echo "$r" | sed 's/^/    /')"
  r=$(broken_links "$fx" README.md docs/guide.md)
  nb=$(echo "$r" | grep -c ': ')
  if [ "$nb" -eq 4 ] && grep -q 'README.md:.*docs/missing.md: no such file' <<< "$r" && grep -q 'README.md:.*#no-such-heading: no heading' <<< "$r" &&
     grep -q 'README.md:.*fig-9.png: no such file' <<< "$r" && grep -q 'docs/guide.md:.*leaves the repository' <<< "$r"; then
    ok "links: the fixture's broken link, broken anchor, figure of no folder and link out of the tree are found, its $(( $(tail -n 1 <<< "$r" | sed 's/checked //') - 4 )) good ones pass"
  else bad "links: on the fixture, expected 4 broken links, got:$(echo; echo "$r" | sed 's/^/    /')"; fi
  r=$(layout_mismatch "$fx")
  [ "$(echo "$r" | grep -c .)" -eq 2 ] && grep -q '^src/model/unlisted.c: not listed' <<< "$r" && grep -q '^src/model/gone.h: listed.*no such file' <<< "$r" &&
    ok "layout: the fixture's unlisted source file and listed missing file are found" ||
    bad "layout: on the fixture, expected src/model/unlisted.c and src/model/gone.h, got:$(echo; echo "$r" | sed 's/^/    /')"
else bad "no fixture folder $FIXTURES (or it cannot be copied)"; fi

# ---- the repository
tree_files . | grep -E '^(src|figures|tests|docs|data|paper|env|\.ci)/|^(README\.md|Makefile)$|\.mk$' | tr '\n' '\0' | xargs -0 -r grep -Il '' -- 2> /dev/null > "$tmp/files"
nfiles=$(wc -l < "$tmp/files")
mapfile -t files < "$tmp/files"
r=$(outside_refs "${files[@]}")
[ -z "$r" ] && ok "references: none of the $nfiles tracked text files refers outside the repository" ||
  bad "references: $(echo "$r" | grep -c .) outside the repository:$(echo; echo "$r" | sed 's/^/    /')"
r=$(broken_links . README.md docs/*.md)
n=$(tail -n 1 <<< "$r" | sed 's/checked //'); r=$(sed '$d' <<< "$r")
[ -z "$r" ] && ok "links: the $n links of README.md and docs/*.md resolve (files, build outputs, headings)" ||
  bad "links: $(echo "$r" | grep -c .) of $n do not resolve:$(echo; echo "$r" | sed 's/^/    /')"
r=$(layout_mismatch .)
[ -z "$r" ] && ok "layout: the $(find src -name '*.[ch]' | wc -l) source files under src/ and the files docs/layout.md lists are the same" ||
  bad "layout: docs/layout.md and src/ differ:$(echo; echo "$r" | sed 's/^/    /')"

echo "selfcontained: $np passed, $nf failed"
[ "$nf" -eq 0 ]
