"""figures/provenance.py: the records beside the numbers, the article's figure macros and PDF
metadata; and, when the smoke workflow has built the article, its PDF's Info dictionary.
Builds nothing heavy: a few tiny HDF5 files in a temporary directory."""
import json
import os
import re
import subprocess
import sys

import h5py
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def git(*args):
    return subprocess.run(
        ["git", *args], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.strip()


def provenance(*args):
    """figures/provenance.py as the workflow runs it: a module, from the repository root."""
    subprocess.run([sys.executable, "-m", "figures.provenance", *args], cwd=ROOT, check=True)


def tiny_run(path, commit=None):
    with h5py.File(path, "w") as f:
        f.attrs["dimension"] = 2
        if commit is not None:
            f.attrs["git_commit"] = commit
        f.create_dataset("x", data=list(range(100)))
    return str(path)


def test_record_names_the_code_and_every_run_read(tmp_path):
    a = tiny_run(tmp_path / "disks_poly15_s1.h5", "abc123def456")
    b = tiny_run(tmp_path / "disks_poly15_s2.h5", b"0123456789ab")
    c = tiny_run(tmp_path / "disks_mono_s1.h5")
    out = tmp_path / "numbers" / "provenance_fig4.json"
    provenance(
        "record",
        "--figure",
        "fig4",
        "--scale",
        "smoke",
        "--variant",
        "mu09",
        "--label",
        "scale: smoke",
        "--out",
        str(out),
        a,
        b,
        c,
    )
    rec = json.loads(out.read_text())
    assert rec["figure"] == "fig4" and rec["scale"] == "smoke" and rec["variant"] == "mu09"
    assert rec["label"] == "scale: smoke"
    assert rec["commit"] == git("rev-parse", "HEAD")
    assert re.fullmatch(r"[0-9a-f]{40}", rec["commit"])
    # the describe of the time of writing: the same commit, dirty or not
    assert rec["describe"].split("-dirty")[0] in git("describe", "--always", "--dirty")
    assert [r["path"] for r in rec["runs"]] == [a, b, c]
    assert [r["git_commit"] for r in rec["runs"]] == ["abc123def456", "0123456789ab", None]
    assert [r["bytes"] for r in rec["runs"]] == [os.path.getsize(p) for p in (a, b, c)]
    assert not list(out.parent.glob("*.tmp"))


def test_record_without_variant_and_the_figure_footer(tmp_path):
    numbers = tmp_path / "fig2.json"
    numbers.write_text("{}")
    run = tiny_run(tmp_path / "spheres3d_poly15_s1.h5", "feed")
    provenance(
        "record",
        "--figure",
        "fig2",
        "--scale",
        "long",
        "--label",
        "committed long runs",
        "--out",
        str(tmp_path / "provenance_fig2.json"),
        run,
    )
    rec = json.loads((tmp_path / "provenance_fig2.json").read_text())
    assert rec["variant"] == ""
    from figures import style

    label = style.source(str(numbers))
    assert label.startswith("committed long runs (") and rec["describe"] in label
    assert style.source(str(tmp_path / "fig9.json")) is None


def test_figure_macros_and_setup_input(tmp_path):
    setup = tmp_path / "setup.tex"
    setup.write_text("\\newcommand{\\scalename}{smoke}")
    out = tmp_path / "figures.tex"
    for _ in range(2):  # a second call leaves setup.tex as it is
        provenance(
            "tex",
            "--figures",
            "../results/committed/figures/",
            "--label",
            "committed long runs",
            "--setup",
            str(setup),
            "--out",
            str(out),
        )
    text = out.read_text()
    assert "\\newcommand{\\figfile}[1]{../results/committed/figures/#1}" in text
    assert "\\newcommand{\\figlabel}{committed long runs}" in text
    assert "\\textit{Committed long runs.}" in text and "\\newcommand{\\figsource}" in text
    assert setup.read_text().count("\\input{generated/figures.tex}") == 1


def test_pdfinfo_carries_commit_and_omits_dates(tmp_path):
    out = tmp_path / "pdfinfo.tex"
    provenance("pdfinfo", "--out", str(out))
    text = out.read_text()
    assert f"ChuteCommit={{{git('rev-parse', 'HEAD')}}}" in text
    assert "ChuteDescribe={" in text and "\\pdfinfoomitdate=1" in text
    assert "\\pdftrailerid{}" in text


def pdf_string(raw):
    """A PDF literal string's bytes (octal and character escapes), decoded (UTF-16 with a BOM)."""
    out, i = bytearray(), 0
    while i < len(raw):
        c = raw[i]
        if c == 0x5C:  # backslash
            m = re.match(rb"\\([0-7]{1,3})", raw[i:])
            if m:
                out.append(int(m.group(1), 8) & 0xFF)
                i += len(m.group(0))
                continue
            nxt = raw[i + 1 : i + 2]
            out += {b"n": b"\n", b"r": b"\r", b"t": b"\t"}.get(nxt, nxt)
            i += 2
            continue
        out.append(c)
        i += 1
    b = bytes(out)
    return b[2:].decode("utf-16-be") if b.startswith(b"\xfe\xff") else b.decode("latin-1")


def info(pdf, key):
    """The value of /key in the PDF (its Info dictionary is written uncompressed by pdfTeX)."""
    m = re.search(rb"/" + key.encode() + rb"\s*\(((?:\\.|[^\\)])*)\)", pdf)
    return None if m is None else pdf_string(m.group(1))


PDF = os.path.join(ROOT, "paper", "main.pdf")


@pytest.mark.skipif(
    not (
        os.path.isfile(PDF)
        and os.path.isfile(os.path.join(ROOT, "paper", "generated", "pdfinfo.tex"))
    ),
    reason="paper/main.pdf not built by the workflow: run the smoke workflow first",
)
def test_article_pdf_metadata():
    with open(PDF, "rb") as f:
        pdf = f.read()
    commit = info(pdf, "ChuteCommit")
    assert commit is not None and re.fullmatch(r"[0-9a-f]{40}", commit), commit
    assert info(pdf, "ChuteDescribe")
    # the Info dictionary itself (the one with ChuteCommit) has no date: the PDF is reproducible
    start = pdf.index(b"/ChuteCommit")
    body = pdf[pdf.rindex(b"<<", 0, start) : pdf.index(b">>", start)]
    assert b"/CreationDate" not in body and b"/ModDate" not in body
