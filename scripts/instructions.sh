#!/usr/bin/env bash
# Instructions per 20 simulated seconds, by cachegrind (the difference of a 25 s and a 5 s
# run, which takes out the start-up): counts do not vary with the machine's load, so two
# builds compare within a fraction of a per cent where wall times vary by tens.
#
#   scripts/instructions.sh            # with target/release/gangway (or $GANGWAY)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${GANGWAY:-target/release/gangway}
count() {
    local log
    log=$(mktemp)
    valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null \
        "$bin" run "$@" --no-record 2>"$log" >/dev/null || { cat "$log"; exit 1; }
    grep -E "I\s+refs" "$log" | tr -d ',' | awk '{print $NF}'
    rm -f "$log"
}
for run in "severe-waves --dynamics multibody" "severe-waves --dynamics equivalent" \
    "operation-severe --dynamics multibody"; do
    # shellcheck disable=SC2086
    long=$(count --scenario $run --duration 25)
    # shellcheck disable=SC2086
    short=$(count --scenario $run --duration 5)
    echo "$run: $(( (long - short) / 1000000 )) M instructions per 20 s"
done
