#!/usr/bin/env bash
# Remakes the README's and the manual's pictures in a headless rerun viewer that renders in
# software: docs/operation-normal.png (the main job at 90 s, the bumper held against the
# turbine), docs/landing.png (the landing scenario at 20 s), docs/crosscheck.png (the luff step on
# both backends, overlaid) and docs/walk-to-work.png (an operability case's AMC hold in the
# walk-to-work layout). Needs: apt install mesa-vulkan-drivers;
# pip install rerun-sdk==0.36.3 pillow.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cargo build --release
gangway=target/release/gangway
"$gangway" run --scenario operation-normal --duration 90 --out "$tmp/operation-normal.rrd" > /dev/null
"$gangway" run --scenario landing --duration 20 --out "$tmp/landing.rrd"
"$gangway" crosscheck --scenario luff-step --out "$tmp/crosscheck.rrd" > /dev/null
"$gangway" run --scenario model/operability/amc.toml --layout walk-to-work --duration 40 \
    --set vessel.sea.hs_m=2.0 --set vessel.sea.heading_deg=150 --out "$tmp/walk-to-work.rrd" > /dev/null
# The pip `rerun` is a Python wrapper; run the real binary so it can be stopped.
viewer=$(python3 -c 'import rerun_cli, os; print(os.path.join(os.path.dirname(rerun_cli.__file__), "rerun"))')

# shoot RECORDING PICTURE: opens the recording, waits for it to draw, saves the picture.
shoot() {
    local port=9899
    "$viewer" --headless --port "$port" --window-size 1600x900 "$1" &
    local pid=$!
    sleep 12 # load the file and draw
    python3 - "$port" "$tmp/shot.png" "$2" <<'PY'
import sys, time
import rerun as rr
from PIL import Image
port, shot, out = sys.argv[1], sys.argv[2], sys.argv[3]
client = rr.experimental.ViewerClient.connect(f"rerun+http://127.0.0.1:{port}/proxy")
client.save_screenshot(shot)
for _ in range(100):  # the viewer writes the file after the call returns
    try:
        image = Image.open(shot)
        image.load()
        break
    except Exception:
        time.sleep(0.1)
image.convert("RGB").save(out, optimize=True)
PY
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    rm -f "$tmp/shot.png"
    echo "wrote $2"
}

shoot "$tmp/operation-normal.rrd" docs/operation-normal.png
shoot "$tmp/landing.rrd" docs/landing.png
shoot "$tmp/crosscheck.rrd" docs/crosscheck.png
shoot "$tmp/walk-to-work.rrd" docs/walk-to-work.png
