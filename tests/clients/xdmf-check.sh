#!/usr/bin/env bash
# Check an XDMF descriptor written by `snapdisk xdmf`: it is valid against the XDMF subset we write
# (tests/clients/xdmf/xdmf-subset.dtd, xmllint), every HDF5 dataset it names exists in the file it names
# with the dimensions it declares (h5ls), and every hyperslab stays inside its dataset.
#   usage: tests/clients/xdmf-check.sh FILE.xmf      prints "xdmf-check: N references, M hyperslabs, ok"
set -euo pipefail
x=$1
dir=$(dirname "$x")
here=$(cd "$(dirname "$0")" && pwd)
xmllint --noout --dtdvalid "$here/xdmf/xdmf-subset.dtd" "$x"
# every HDF reference: its declared dimensions and file:path
refs=$(sed -n 's/.*<DataItem Dimensions="\([0-9 ]*\)"[^>]*Format="HDF">\([^<]*\)<\/DataItem>.*/\1|\2/p' "$x" | sort -u)
n=0
while IFS='|' read -r dims ref; do
  [ -n "$ref" ] || continue
  f=${ref%%:*}; p=${ref#*:}
  case $f in /*) ;; *) f=$dir/$f ;; esac
  got=$( (h5ls "$f$p" 2>/dev/null || true) | sed -n 's/.*Dataset {\([^}]*\)}.*/\1/p' | tr -d ' ' | tr ',' ' ' | sed 's#/[0-9A-Za-z]*##g')
  if [ "$got" != "$dims" ]; then echo "xdmf-check: $x: $ref declared {$dims}, the file has {${got:-no such dataset}}" >&2; exit 1; fi
  n=$((n + 1))
done <<< "$refs"
# hyperslabs: "start_r start_c stride_r stride_c count_r count_c" then the source's "rows cols"
bad=$(awk '
  /ItemType="HyperSlab"/ { want = 1; next }
  want == 1 && /Format="XML"/ { gsub(/.*">|<\/DataItem>.*/, ""); split($0, s, " "); want = 2; next }
  want == 2 && /Format="HDF"/ { match($0, /Dimensions="[0-9 ]*"/); d = substr($0, RSTART + 12, RLENGTH - 13); split(d, D, " ");
    n++; if (s[1] + (s[5] - 1) * s[3] >= D[1] || s[2] + (s[6] - 1) * s[4] >= D[2]) { print "slab " s[1] " " s[2] " outside {" d "}"; exit }
    want = 0 }
  END { print "n=" n + 0 }' "$x")
case $bad in n=*) ;; *) echo "xdmf-check: $x: $bad" >&2; exit 1 ;; esac
echo "xdmf-check: $x: $n references, ${bad#n=} hyperslabs, valid"
