"""The user guide's Python snippets run: every ```python block of README.md and of the
chapters in docs/src/ is run as a script of its own (``python snippet.py``, as a reader would
run it), each in a fresh folder with the repository's scenarios/ and data/ linked, so a
snippet that no longer runs fails the suite. The Rust snippets are
doctests (docs/doctest), the shell ones run in crates/tac-cli/tests/guide.rs."""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]


def _snippets() -> list[tuple[str, int, str]]:
    pages = sorted((REPO / "docs" / "src").glob("*.md")) + [REPO / "README.md"]
    out = []
    for page in pages:
        lines = page.read_text(encoding="utf-8").splitlines()
        i = 0
        while i < len(lines):
            if lines[i].strip() == "```python":
                start = i + 1
                j = start
                while lines[j].strip() != "```":
                    j += 1
                out.append((page.relative_to(REPO).as_posix(), start, "\n".join(lines[start:j]) + "\n"))
                i = j
            i += 1
    return out


SNIPPETS = _snippets()


def test_the_guide_has_python_snippets() -> None:
    assert len(SNIPPETS) >= 3, SNIPPETS


@pytest.mark.parametrize("page,line,code", SNIPPETS, ids=[f"{p}:{n}" for p, n, _ in SNIPPETS])
def test_snippet_runs(page: str, line: int, code: str, tmp_path: pathlib.Path) -> None:
    for d in ("scenarios", "data"):
        os.symlink(REPO / d, tmp_path / d)
    script = tmp_path / "snippet.py"
    script.write_text(code, encoding="utf-8")
    # The reader has `tac` installed: this repository's build (with libtac_fmu.so beside it).
    env = dict(os.environ, PATH=f"{REPO / 'target' / 'debug'}{os.pathsep}{os.environ.get('PATH', '')}")
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True,
                       text=True, timeout=600, env=env)
    assert r.returncode == 0, f"{page}:{line}: the snippet failed:\n{code}\n{r.stdout}\n{r.stderr}"
