"""How long `tac view`'s page of a 20-minute run at 50 Hz takes to open in headless chromium,
against the leanest three.js page in the same browser, timed in the same run; prints medians,
the ratio and the file's size.

    python bindings/python/bench/bench_view.py [--loads N] [--duration S]

The view: the paper's scenario (1200 s, series at 50 Hz: 60 000 rows, 30 000 frames at 25 Hz).
The baseline: the same vendored three.js inlined in a page that makes a WebGL renderer and
draws one box, what any three.js view pays before it shows anything (parse, WebGL context,
first shader compile). Time to open: from the navigation's start to the first frame drawn
(`tacView.loadedMs`, `window.readyMs`: `performance.now()` in the page), each load in a fresh
tab of one browser. Chromium is Debian's (`$TAC_CHROMIUM` or `chromium` on the PATH), WebGL
through SwiftShader (no GPU), as the tests run it.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import tempfile
from pathlib import Path

from playwright.sync_api import sync_playwright

import tac

REPO = Path(__file__).resolve().parents[3]
THREE = REPO / "crates" / "tac-view" / "vendor" / "three" / "three.min.js"
ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]

BASELINE = """<!DOCTYPE html><html><head><meta charset="utf-8"></head>
<body style="margin:0"><canvas id="c" style="width:100%;height:100%"></canvas>
<script>{three}</script>
<script>
var canvas = document.getElementById('c');
var r = new THREE.WebGLRenderer({{canvas: canvas, antialias: true}});
r.setSize(1280, 800, false);
var scene = new THREE.Scene(), camera = new THREE.PerspectiveCamera(45, 1.6, 0.1, 100);
camera.position.set(3, 3, 3); camera.lookAt(0, 0, 0);
scene.add(new THREE.HemisphereLight(0xffffff, 0x333333, 1));
scene.add(new THREE.Mesh(new THREE.BoxBufferGeometry(1, 1, 1), new THREE.MeshLambertMaterial({{color: 0x8899aa}})));
r.render(scene, camera);
window.readyMs = performance.now();
document.body.setAttribute('data-ready', '1');
</script></body></html>"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loads", type=int, default=7)
    parser.add_argument("--duration", type=float, default=1200.0)
    args = parser.parse_args()
    chromium = os.environ.get("TAC_CHROMIUM") or shutil.which("chromium")
    if chromium is None:
        raise SystemExit("no chromium: scripts/install-chromium.sh, or set TAC_CHROMIUM")
    run = tac.simulate(tac.Scenario.paper().replace(
        {"duration": args.duration, "output.series_hz": 50.0}))
    with tempfile.TemporaryDirectory() as tmp:
        view = Path(tmp) / "view.html"
        tac.view(run, view)
        base = Path(tmp) / "baseline.html"
        base.write_text(BASELINE.format(three=THREE.read_text(encoding="utf-8")), encoding="utf-8")
        times: dict[str, list[float]] = {"view": [], "baseline": []}
        with sync_playwright() as p:
            b = p.chromium.launch(executable_path=chromium, args=ARGS)
            for _ in range(args.loads):  # alternated, so both see the same machine
                for name, path, expr in (("view", view, "tacView.loadedMs"),
                                         ("baseline", base, "window.readyMs")):
                    page = b.new_page(viewport={"width": 1280, "height": 800})
                    page.goto(path.as_uri())
                    page.wait_for_selector("body[data-ready='1']", timeout=120_000)
                    times[name].append(float(page.evaluate(expr)))
                    page.close()
            b.close()
        v, bl = statistics.median(times["view"]), statistics.median(times["baseline"])
        print(f"view of {args.duration:.0f} s at 50 Hz: {view.stat().st_size / 1e6:.1f} MB, "
              f"{run.series['t'].size} series rows")
        print(f"open to first frame, median of {args.loads}: view {v:.0f} ms, "
              f"baseline three.js page {bl:.0f} ms, ratio {v / bl:.2f}")
        print("  view:    ", " ".join(f"{t:.0f}" for t in times["view"]))
        print("  baseline:", " ".join(f"{t:.0f}" for t in times["baseline"]))


if __name__ == "__main__":
    main()
