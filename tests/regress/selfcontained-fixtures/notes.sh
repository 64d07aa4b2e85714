#!/bin/sh
# inside the tree: src/../docs/guide.md, cd "$(dirname "$0")/../..", the pattern /work/|/home/
cat ../shared/design/notes.txt
# see AMBIGUITIES.md point 3
# measured in PERFORMANCE.md
ls /work/main/data
cd ../elsewhere
