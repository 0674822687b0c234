"""Every TikZ file the project ships or writes compiles with pdflatex and only
``\\usepackage{tikz}``: the committed ``results/**/*.tikz``, the regenerated figures
(``results/figures/*.tex``) and freshly exported traces; each picture of a freshly exported
trace fits the text block of the page.  Skipped where pdflatex is not installed (``.ci/run``
installs a small TeX Live)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from test_export import _pdflatex_class
from test_html import fresh_trace

from verifier.report.export import export, load_export_input

ROOT = Path(__file__).resolve().parents[2]
TRACES = [ROOT / "results" / "counterexamples" / "theorem-3.json", ROOT / "results" / "checker" / "i4-box5" / "lemma-40.json"]


def shipped_tikz() -> list[Path]:
    return sorted((ROOT / "results").rglob("*.tikz")) + sorted((ROOT / "results" / "figures").glob("*.tex"))


def _pictures(text: str) -> list[str]:
    return re.findall(r"\\begin\{tikzpicture\}.*?\\end\{tikzpicture\}", text, re.S)


def test_every_tikz_file_compiles_and_trace_pictures_fit_a_page(tmp_path):
    cls = _pdflatex_class()
    if cls is None:
        pytest.skip("pdflatex is not installed (Debian: texlive-latex-base texlive-pictures)")
    files: list[tuple[str, str]] = []
    for i, f in enumerate(shipped_tikz()):
        files.append((f"shipped{i}.tex", f.read_text(encoding="utf-8")))
    fresh = [json.loads(p.read_text()) for p in TRACES] + [fresh_trace()]
    assert shipped_tikz() and len(files) == len(shipped_tikz())
    fresh_names = []
    for i, tr in enumerate(fresh):
        name = f"fresh{i}.tex"
        files.append((name, export(load_export_input(json.dumps(tr)), "tikz")))
        fresh_names.append(name)
    body = []
    for name, text in files:
        (tmp_path / name).write_text(text, encoding="utf-8")
        body.append(f"\\typeout{{INPUT {name}}}\\input{{{name}}}\\par\\clearpage")
    measures = []
    for name in fresh_names:
        for j, pic in enumerate(_pictures((tmp_path / name).read_text())):
            measures.append(f"\\setbox0=\\hbox{{{pic}}}\\typeout{{SIZE {name} {j} W=\\the\\wd0;"
                            f"H=\\the\\dimexpr\\ht0+\\dp0\\relax;}}")
    doc = (f"\\documentclass{{{cls}}}\n\\usepackage{{tikz}}\n\\begin{{document}}\n"
           "\\typeout{TEXT \\the\\textwidth\\space\\the\\textheight}\n" + "\n".join(body + measures)
           + "\n\\end{document}\n")
    (tmp_path / "all.tex").write_text(doc, encoding="utf-8")
    res = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "all.tex"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)
    log = (tmp_path / "all.log").read_text(encoding="utf-8", errors="replace")
    inputs = re.findall(r"^INPUT (\S+)", log, re.M)
    assert res.returncode == 0, f"pdflatex failed in {inputs[-1] if inputs else '?'}:\n{res.stdout[-1500:]}"
    assert inputs == [n for n, _ in files] and (tmp_path / "all.pdf").exists()

    def pt(s: str) -> float:
        return float(s.removesuffix("pt"))

    tw, th = map(pt, re.search(r"^TEXT (\S+) (\S+)", log, re.M).groups())
    sizes = re.findall(r"^SIZE (\S+) (\d+) W=([\d.]+pt);H=([\d.]+pt);", log, re.M)
    assert {n for n, *_ in sizes} == set(fresh_names)
    for name, j, w, h in sizes:
        assert pt(w) <= tw and pt(h) <= th, f"{name} picture {j}: {w} x {h} exceeds {tw}pt x {th}pt"
    # the 12-event trace of Theorem 3 is one picture
    assert len([s for s in sizes if s[0] == fresh_names[0]]) == 1
    if shutil.which("pdfinfo"):
        pages = int(re.search(r"Pages:\s+(\d+)", subprocess.run(["pdfinfo", "all.pdf"], cwd=tmp_path,
                                                                   capture_output=True, text=True).stdout).group(1))
        assert pages >= len(files)
