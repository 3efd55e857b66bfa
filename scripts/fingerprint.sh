#!/usr/bin/env bash
# The twin's behaviour as files, to compare two builds bit for bit: every shipped scenario's
# summary on both backends (its wall-clock fields removed, the rest as written), and a small
# operability study's tables.
#
#   scripts/fingerprint.sh DIR            # with target/release/gangway (or $GANGWAY)
#   diff -r BEFORE AFTER && echo identical
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${GANGWAY:-target/release/gangway}
out=$1
mkdir -p "$out"
for file in model/scenarios/*.toml; do
    name=$(basename "$file" .toml)
    for backend in multibody equivalent; do
        "$bin" run --scenario "$name" --dynamics "$backend" --no-record \
            --summary "$out/$name-$backend.json" 2>/dev/null
        python3 - "$out/$name-$backend.json" <<'PY'
import json, sys
path = sys.argv[1]
s = json.load(open(path))
for wall in ("wall_time_s", "real_time_factor", "controller_wall_time_s"):
    s.pop(wall, None)
json.dump(s, open(path, "w"), indent=1, sort_keys=True)
PY
    done
done
"$bin" operability --hs-m 1:3:1 --tp-s 6:10:4 --heading-deg 90:180:90 --duration-s 10 \
    --mode both --out "$out/study" 2>/dev/null
echo "$(ls "$out" | wc -l) files in $out"
