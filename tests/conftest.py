"""Fixtures shared by several test files.

``docs_site``: the documentation site, built once per test session and read by both
test_sphinx_docs.py (the build and its pages) and test_docs_browser.py (the pages in Chromium).
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[1] / "docs"


@dataclass(frozen=True)
class DocsSite:
    """A built documentation site: its folder and what the build printed."""

    html: Path
    returncode: int
    stderr: str


@pytest.fixture(scope="session")
def docs_site(tmp_path_factory) -> DocsSite:
    """The site as published: ``python -m sphinx -b html docs OUT``, notebooks executed.

    The notebooks are executed here (about 50 s of the build's 60 s on two cores) because a reader
    sees their outputs: the LaTeX of every ``math(...)`` call and the matplotlib figures. Warnings
    are errors (``-W --keep-going``); a notebook that raises is a warning here, not the end of the
    build (as it is in conf.py), so one broken notebook fails the build test, and the browser test
    still reads every page.
    """
    pytest.importorskip("sphinx")
    pytest.importorskip("myst_nb")
    html = tmp_path_factory.mktemp("docs_html")
    environment = {**os.environ, "MECVOO_DOCS_EXECUTE": "force"}
    result = subprocess.run(
        [sys.executable, "-m", "sphinx", "-b", "html", "-q", "-E", "-W", "--keep-going",
         "-D", "nb_execution_raise_on_error=0", str(DOCS), str(html)],
        capture_output=True, text=True, env=environment, check=False,
    )  # fmt: skip
    return DocsSite(html, result.returncode, result.stderr)


@pytest.fixture(autouse=True, scope="session")
def _float_calls_stay_python():
    """Float calls keep their straight-line Python form for the whole session, so that a test's
    floats do not depend on how many calls the tests before it made (the switch to the
    compiled scalar forms after ``FLOAT_CALLS_TO_LOAD`` calls is tested on its own, with its
    own counts, in test_fast_kernels.py)."""
    from mecvoo import _fast_kernels

    saved = _fast_kernels.FLOAT_CALLS_TO_LOAD
    _fast_kernels.FLOAT_CALLS_TO_LOAD = 2**62
    _fast_kernels.forget_float_kernels()  # float calls made while collecting the tests
    yield
    _fast_kernels.FLOAT_CALLS_TO_LOAD = saved
