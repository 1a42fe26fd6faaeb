"""The documentation site builds: guide pages, notebooks, one API page per module.

The site is built once per session by the ``docs_site`` fixture (conftest.py) as it is published,
``python -m sphinx -b html docs docs/_build/html`` with the notebooks executed, warnings as
errors. test_docs_browser.py reads the same build in Chromium.
"""

import re

import pytest

pytest.importorskip("sphinx")
pytest.importorskip("myst_nb")


#: A record that a notebook's kernel process, not the build, writes on the build's stderr:
#: tornado's report of an exception in a ZMQ stream callback, which a kernel can log as it shuts
#: down (a race: seen once in CI, where the other documentation tests passed, after more than ten
#: clean fresh-clone builds; ipykernel 7.4, pyzmq 27.3). A notebook that fails to execute is still a
#: problem here: myst-nb reports it as a Sphinx warning.
KERNEL_SHUTDOWN_LOG = re.compile(
    r"ERROR:tornado\.general:Uncaught exception in ZMQStream callback$"
)


def _problems(stderr: str) -> list[str]:
    return [
        line
        for line in stderr.splitlines()
        if ("ERROR" in line or "WARNING:" in line) and not KERNEL_SHUTDOWN_LOG.match(line)
    ]


def test_docs_build_with_warnings_as_errors(docs_site):
    assert docs_site.returncode == 0, "\n".join(_problems(docs_site.stderr)) or docs_site.stderr
    problems = _problems(docs_site.stderr)
    assert not problems, "\n".join(problems)
    for page in ["index.html", "conventions.html", "api/rotations.html", "api/earth.html",
                 "examples/exam_solved_pt.html", "design_studies.html"]:  # fmt: skip
        assert (docs_site.html / page).exists(), page
    assert "dcm_from_euler" in (docs_site.html / "api" / "rotations.html").read_text()


def test_notebook_formulas_are_math_not_text(docs_site):
    """The notebooks' $...$ and $$...$$ become the markup MathJax typesets (myst's dollarmath),
    and the pages load MathJax from the build's own _static folder, not from a CDN."""
    page = (docs_site.html / "examples" / "exam_solved_en.html").read_text()
    inline = re.findall(r'<span class="math notranslate nohighlight">\\\((.*?)\\\)</span>', page)
    assert r"\phi" in inline, inline
    scripts = re.findall(r'<script[^>]*src="([^"]*mathjax[^"]*)"', page)
    assert len(scripts) == 1, scripts
    assert re.fullmatch(r"\.\./_static/mathjax/tex-mml-chtml\.js(\?v=\w+)?", scripts[0]), scripts
    assert (docs_site.html / "_static" / "mathjax" / "tex-mml-chtml.js").is_file()
    assert (docs_site.html / "_static" / "mathjax" / "output" / "chtml" / "fonts").is_dir()


def test_latex_outputs_with_text_are_text(docs_site):
    """An output of text with $...$ formulas (IPython's Latex, mecvoo's text()) is text with
    formulas, as in Jupyter, not one display formula with literal dollars in it."""
    block = re.compile(r'<div class="output text_latex math[^"]*">(.*?)</div>', flags=re.DOTALL)
    pages = (docs_site.html / "examples").glob("*.html")
    outputs = [formula for page in pages for formula in block.findall(page.read_text())]
    assert outputs  # the math() outputs
    assert not [formula for formula in outputs if re.search(r"(?<!\\)\$", formula)]
