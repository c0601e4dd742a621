"""``tac.view`` in a real browser: Debian's ``chromium``, headless, driven by Playwright (issue 33).

The page is opened from its file with no network; at two slider positions the 3D canvas is
taken as a screenshot: it is not blank, the pixels differ where the arms are drawn, the readout
equals the series at the cursor's time, the drawn TCP is the simulator's p_c^n, and the browser
logged no error.
"""

from __future__ import annotations

import io
import os
import pickle
import shutil
from pathlib import Path
from typing import Any, Iterator

import numpy as np
import pytest

import tac

#: The browser: $TAC_CHROMIUM, else Debian's `chromium` on the PATH (scripts/install-chromium.sh).
CHROMIUM = os.environ.get("TAC_CHROMIUM") or shutil.which("chromium")
#: WebGL without a GPU: SwiftShader, Chromium's own software renderer.
ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    if CHROMIUM is None:
        pytest.fail("no chromium: install Debian's package (scripts/install-chromium.sh) "
                    "or set TAC_CHROMIUM to the browser's executable")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def run() -> tac.SimResult:
    return tac.simulate(tac.Scenario.paper().replace(
        {"duration": 60.0, "settle": 10.0, "output.series_hz": 50.0}))


class Page:
    """A view opened in the browser, with what its console said."""

    def __init__(self, browser: Any, path: Path) -> None:
        self.errors: list[str] = []
        self.page = browser.new_page(viewport={"width": 1200, "height": 800})
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(path.as_uri())
        self.page.wait_for_selector("body[data-ready='1']", timeout=60_000)

    def slide_to(self, index: int) -> None:
        """Moves the slider as a user's drag does: its value, then its `input` event."""
        self.page.locator("#slider").evaluate(
            "(el, i) => { el.value = String(i); el.dispatchEvent(new Event('input')); }", index)

    def canvas(self) -> np.ndarray:
        from PIL import Image

        png = self.page.locator("#canvas").screenshot()
        return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)

    def readout(self, name: str) -> float:
        return float(self.page.get_attribute(f"#ro-{name}", "data-value"))

    def js(self, expr: str) -> Any:
        return self.page.evaluate(expr)


def at_time(run: tac.SimResult, t: float) -> int:
    i = int(np.argmin(np.abs(run.series["t"] - t)))
    assert run.series["t"][i] == pytest.approx(t, abs=1e-9)
    return i


def test_the_view_moves_reads_out_the_series_and_logs_no_error(browser, run, tmp_path):
    path = tmp_path / "view.html"
    tac.view(run, path)
    page = Page(browser, path)
    n = page.js("tacView.count")
    assert n == 1500  # 60 s at 25 Hz

    shots, boxes = [], []
    for index in (400, 1100):
        page.slide_to(index)
        assert page.js("tacView.index()") == index
        shots.append(page.canvas())
        boxes.append(page.js("tacView.armsBox()"))
        # The readout at the cursor is the series' value at that time.
        t = page.readout("t")
        i = at_time(run, t)
        assert t == pytest.approx(index * 0.04, abs=1e-9)
        assert page.readout("ec") == run.series["e_c"][i]
        assert page.readout("es") == run.series["e_s"][i]
        assert page.page.inner_text("#ro-ec") == f"{run.series['e_c'][i] * 1e3:.3f} mm"
        assert page.page.inner_text("#ro-mode") == str(run.series["mode"][i])
        # The drawn TCP and plate are where the simulator put p_c^n (float32 frames).
        np.testing.assert_allclose(page.js("tacView.tcp()"), run.series["p_c_n"][i], atol=1e-4)
        # The drawn sea is tac-sea's sum of the page's components (cargo test -p tac-view
        # checks those against the vessel's heave).
        waves = np.array(page.js(
            "JSON.parse(document.getElementById('tac-data').textContent).sea.components"))
        a, w, kx, ky, ph = waves.T
        for x, y in ((0.0, 0.0), (40.0, -25.0)):
            expected = float(np.sum(a * np.cos(w * t - kx * x - ky * y + ph)))
            assert page.js(f"tacView.seaHeight({x}, {y})") == pytest.approx(expected, abs=1e-9)

    for img in shots:
        # Not blank: many colours, real contrast.
        assert img.std() > 10 and len(np.unique(img.reshape(-1, 3), axis=0)) > 200
    # The arms moved between the two moments: the pixels differ inside their boxes.
    x0 = int(max(0, min(b["x0"] for b in boxes)))
    y0 = int(max(0, min(b["y0"] for b in boxes)))
    x1 = int(min(shots[0].shape[1], max(b["x1"] for b in boxes)))
    y1 = int(min(shots[0].shape[0], max(b["y1"] for b in boxes)))
    assert x1 - x0 > 20 and y1 - y0 > 20, boxes
    crop = [s[y0:y1, x0:x1] for s in shots]
    changed = np.abs(crop[0] - crop[1]).sum(axis=2) > 30
    assert changed.mean() > 0.02, f"{changed.mean():.4f} of the arms' box changed"
    assert page.errors == []


def test_the_view_opens_at_the_worst_moment_and_at_an_address_time(browser, run, tmp_path):
    path = tmp_path / "worst.html"
    v = tac.view(run, path, at="worst-e_c")
    assert v.path == path and "srcdoc" in v._repr_html_()
    assert pickle.loads(pickle.dumps(v)) == v and v != tac.View(v.html)
    page = Page(browser, path)
    settled = run.series["t"] >= run.settle
    assert page.readout("ec") == run.series["e_c"][settled].max()
    # The address overrides it: #t=30 opens at 30 s.
    page.page.goto(path.as_uri() + "#t=30")
    page.page.wait_for_selector("body[data-ready='1']")
    assert page.readout("t") == pytest.approx(30.0)
    # Play moves the cursor forward; pause stops it.
    page.page.click("#play")
    page.page.wait_for_function("tacView.index() > 760", timeout=30_000)
    page.page.click("#play")
    stopped = page.js("tacView.index()")
    page.page.wait_for_timeout(300)
    assert page.js("tacView.index()") == stopped
    assert page.errors == []


def test_bad_arguments_are_refused_by_name(run):
    with pytest.raises(tac.TacError, match="at"):
        tac.view(run, at="worst")
    with pytest.raises(tac.TacError, match="frame_hz"):
        tac.view(run, frame_hz=0.0)
    with pytest.raises(TypeError, match="at must be"):
        tac.view(run, at=True)
    quiet = tac.simulate(tac.Scenario.paper().replace(
        {"duration": 5.0, "settle": 1.0, "output.series_hz": 0.0}))
    with pytest.raises(tac.TacError, match="series_hz"):
        tac.view(quiet)
    # A time opens at the nearest frame.
    v = tac.view(run, at=12.35)
    assert '"start":309' in v.html
