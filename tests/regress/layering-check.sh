#!/usr/bin/env bash
# The layers of src/ hold (docs/layout.md, "src"): every `#include "..."` of a file in src/<folder>/
# names a header of a folder that folder may use:
#   model    model
#   solvers  model solvers
#   fluid    model solvers fluid, and of io only progress.h (the swimmer's status line)
#   tasks    model solvers fluid tasks io
#   io       io
#   tools    model io tools
#   src/main.c  every folder
# A quoted include that names no header under src/ fails too. The check first runs on its fixture
# (tests/regress/layering-fixtures/: a tree with three forbidden includes, an unknown header and two
# allowed includes) and must report exactly those four. Last line: "layering: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
np=0; nf=0
ok() { np=$((np + 1)); echo "layering: ok   $*"; }
bad() { nf=$((nf + 1)); echo "layering: FAIL $*"; }

# ROOT -> one line per include that breaks the layers: "file:line: what"
violations() {
  (cd "$1" && find src -name '*.[ch]' -type f | sort | LC_ALL=C xargs -r awk '
    BEGIN {
      A["model"] = " model "; A["solvers"] = " model solvers "; A["fluid"] = " model solvers fluid "
      A["tasks"] = " model solvers fluid tasks io "; A["io"] = " io "; A["tools"] = " model io tools "
      A["."] = " model solvers fluid tasks io tools "
      X["fluid"] = " io/progress.h "   # single headers allowed beyond the folders
      while (("find src -name \"*.h\" -type f" | getline h) > 0) { n = split(h, P, "/"); H[P[n]] = (n == 2 ? "." : P[2]) }
    }
    FNR == 1 { n = split(FILENAME, P, "/"); dir = (n == 2 ? "." : P[2]) }
    /^[ \t]*#[ \t]*include[ \t]*"/ {
      inc = $0; sub(/^[^"]*"/, "", inc); sub(/".*/, "", inc); name = inc; sub(/.*\//, "", name)
      if (!(name in H)) { printf "%s:%d: includes \"%s\", which is no header under src/\n", FILENAME, FNR, inc; next }
      d = H[name]
      if (!(dir in A)) { printf "%s:%d: %s is no folder of the layers\n", FILENAME, FNR, dir; next }
      if (index(A[dir], " " d " ") || index(X[dir], " " d "/" name " ")) next
      a = A[dir]; gsub(/^ | $/, "", a); gsub(/ /, ", ", a); x = X[dir]; gsub(/^ | $/, "", x)
      printf "%s:%d: includes %s of src/%s, but src/%s may include only %s%s\n", FILENAME, FNR, name, d, dir, a, \
        (x != "" ? " and " x : "")
    }')
}

fx=tests/regress/layering-fixtures
if [ -d "$fx/src" ]; then
  r=$(violations "$fx")
  got=$(sed -n 's/^\([^:]*:[0-9]*\):.*/\1/p' <<< "$r" | tr '\n' ' ')
  want="src/fluid/flow.c:3 src/io/store.c:2 src/model/shape.h:4 src/model/shape.h:5 "
  [ "$got" = "$want" ] && ok "the fixture's three includes against the layers and its unknown header are found, its two allowed ones are not" ||
    bad "on the fixture, expected $want, got:$(echo; echo "$r" | sed 's/^/    /')"
else bad "no fixture folder $fx"; fi

n=$(find src -name '*.[ch]' -type f | xargs grep -c '^[ \t]*#[ \t]*include[ \t]*"' | awk -F: '{ s += $2 } END { print s + 0 }')
r=$(violations .)
[ -z "$r" ] && ok "the $n quoted includes of src/ keep the layers model < solvers < fluid < tasks (io, tools, main.c as docs/layout.md says)" ||
  bad "$(grep -c . <<< "$r") of the $n quoted includes of src/ break the layers:$(echo; echo "$r" | sed 's/^/    /')"
echo "layering: $np passed, $nf failed"
[ "$nf" -eq 0 ]
