#!/usr/bin/env bash
# Remakes docs/landing.png: the landing scenario at 20 s in a headless rerun viewer that
# renders in software. Needs: apt install mesa-vulkan-drivers; pip install rerun-sdk==0.36.3.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
cargo run --release -- run --scenario landing --duration 20 --out "$tmp/landing.rrd"
# The pip `rerun` is a Python wrapper; run the real binary so it can be stopped.
viewer=$(python3 -c 'import rerun_cli, os; print(os.path.join(os.path.dirname(rerun_cli.__file__), "rerun"))')
port=9899
"$viewer" --headless --port "$port" --window-size 1600x900 "$tmp/landing.rrd" &
pid=$!
trap 'kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
sleep 12 # load the file and draw
python3 - "$port" "$tmp/shot.png" <<'PY'
import sys, time
import rerun as rr
from PIL import Image
port, shot = sys.argv[1], sys.argv[2]
client = rr.experimental.ViewerClient.connect(f"rerun+http://127.0.0.1:{port}/proxy")
client.save_screenshot(shot)
for _ in range(100):  # the viewer writes the file after the call returns
    try:
        image = Image.open(shot)
        image.load()
        break
    except Exception:
        time.sleep(0.1)
image.convert("RGB").save("docs/landing.png", optimize=True)
PY
echo "wrote docs/landing.png"
