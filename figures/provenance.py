"""Provenance of the workflow's outputs: which code measured which run files, and the article's
PDF metadata.

    provenance.py record --figure fig1 --scale smoke --label "scale: smoke" \\
        --out provenance_fig1.json RUN.h5...
    provenance.py tex --figures ../results/committed/figures --label "committed long runs" \
        --setup paper/generated/setup.tex --out paper/generated/figures.tex
    provenance.py pdfinfo --out paper/generated/pdfinfo.tex

`record` writes a JSON record beside a figure's numbers (results/<scale>/numbers/figN.json), as
provenance_figN.json (not fig*.json, which figures/tables.py merges):
the commit (`git rev-parse HEAD`), `git describe --always --dirty`, the scale, the variant (""
for none), the label the figure prints (style.source), and each run file read, with its size in
bytes and the `git_commit` attribute at the root of the HDF5 file (the commit of the binary that
ran it). `tex` writes the macros through which paper/main.tex includes Figures 1-5
(\\figfile{figN}, \\figlabel, \\figsource) and makes setup.tex input them. `pdfinfo` writes the
commit and `git describe --dirty` into the PDF's Info dictionary (hyperref's pdfinfo) and drops
the creation date and trailer ID, so the same sources give the same PDF.
"""
import argparse
import json
import os
import subprocess

from figures import runs

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def git(*args, cwd=ROOT):
    """Output of `git ARGS` in the repository, or "unknown" (no git, not a checkout)."""
    try:
        out = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return out.stdout.strip() or "unknown"


def commit():
    return git("rev-parse", "HEAD")


def describe():
    return git("describe", "--always", "--dirty")


def run_file(path):
    """Path, size and the root `git_commit` attribute (None if absent or unreadable) of a run."""
    entry = {"path": path, "bytes": os.path.getsize(path), "git_commit": None}
    try:
        value = runs.attributes(path, "/").get("git_commit")
    except OSError as e:
        entry["error"] = str(e)
        return entry
    if isinstance(value, bytes):
        value = value.decode()
    entry["git_commit"] = None if value is None else str(value)
    return entry


def record(runs, figure, scale, variant="", label=""):
    """The provenance record of a figure's numbers measured from `runs`."""
    return {
        "figure": figure,
        "scale": scale,
        "variant": variant or "",
        "label": label,
        "commit": commit(),
        "describe": describe(),
        "runs": [run_file(p) for p in runs],
    }


def write(path, text):
    """Writes through a temporary file and a rename."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = f"{path}.tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def tex_escape(s):
    """Text safe in a LaTeX argument (the labels, paths and git descriptions written here)."""
    out = []
    for c in s:
        if c in "\\":
            out.append(r"\textbackslash{}")
        elif c in "&%$#_{}":
            out.append("\\" + c)
        elif c in "~^":
            out.append(rf"\string{c}")
        else:
            out.append(c)
    return "".join(out)


def pdf_string(s):
    """Plain characters for a PDF Info string: no backslashes or parentheses."""
    return "".join(c for c in s if c.isprintable() and c not in "\\(){}%#")


FIGURES_TEX = r"""%% Written by figures/provenance.py (rules/paper.smk): the files of Figures 1-5
%% and their source.
\newcommand{\figfile}[1]{%(dir)s/#1}
\newcommand{\figlabel}{%(label)s}
%% \figsource, after \includegraphics in a figure: its \caption starts with the label.
%% (@ is a letter here; its catcode is restored at the end, as main.tex inputs this under
%% \makeatletter.)
\expandafter\edef\csname chute@figat\endcsname{\catcode`\noexpand\@=\the\catcode`\@\relax}
\makeatletter
\newcommand{\figsource}{\let\chute@plaincaption\caption
  \def\caption{\@ifnextchar[\chute@sourcecaption@opt\chute@sourcecaption}}
\def\chute@sourcecaption#1{\chute@plaincaption{\chute@sourcelabel#1}}
\def\chute@sourcecaption@opt[#1]#2{\chute@plaincaption[#1]{\chute@sourcelabel#2}}
\def\chute@sourcelabel{\textit{%(Label)s.}\ }
\csname chute@figat\endcsname
\InputIfFileExists{generated/pdfinfo.tex}{}{}
"""

PDFINFO_TEX = r"""%% Written by figures/provenance.py when the article is built (rule paper).
\hypersetup{pdfinfo={ChuteCommit={%(commit)s},ChuteDescribe={%(describe)s}},
  pdfkeywords={commit %(commit)s, %(describe)s}}
\ifdefined\pdfinfoomitdate \pdfinfoomitdate=1 \fi
\ifdefined\pdftrailerid \pdftrailerid{} \fi
"""


def figures_tex(directory, label):
    label = tex_escape(label)
    return FIGURES_TEX % {
        "dir": directory.rstrip("/"),
        "label": label,
        "Label": label[:1].upper() + label[1:],
    }


def pdfinfo_tex():
    return PDFINFO_TEX % {"commit": pdf_string(commit()), "describe": pdf_string(describe())}


SETUP_LINE = "\\input{generated/figures.tex}\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("record", help="the record of a figure's numbers")
    r.add_argument("--figure", required=True)
    r.add_argument("--scale", required=True)
    r.add_argument("--variant", default="")
    r.add_argument("--label", default="")
    r.add_argument("--out", required=True)
    r.add_argument("runs", nargs="*")
    t = sub.add_parser("tex", help="generated/figures.tex: \\figfile, \\figlabel, \\figsource")
    t.add_argument("--figures", required=True, help="directory of fig1 ... fig5, from paper/")
    t.add_argument("--label", required=True)
    t.add_argument("--setup", help="setup.tex to end with \\input{generated/figures.tex}")
    t.add_argument("--out", required=True)
    p = sub.add_parser("pdfinfo", help="generated/pdfinfo.tex: commit and describe in the PDF")
    p.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.what == "record":
        rec = record(a.runs, a.figure, a.scale, a.variant, a.label)
        write(a.out, json.dumps(rec, indent=1) + "\n")
    elif a.what == "tex":
        write(a.out, figures_tex(a.figures, a.label))
        if a.setup:
            with open(a.setup) as f:
                text = f.read()
            if SETUP_LINE not in text:
                write(a.setup, text + ("" if text.endswith("\n") else "\n") + SETUP_LINE)
    else:
        write(a.out, pdfinfo_tex())


if __name__ == "__main__":
    main()
