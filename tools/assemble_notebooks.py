"""Assemble the chapter notebooks from their parts and execute them.

Each chapter notebook in ``notebooks/`` is built from MyST-markdown parts in
``notebooks/parts/`` (jupytext ``md:myst`` format), so that several people can
write one chapter without editing the same ``.ipynb``.  A part belongs to the
chapter whose key its file name starts with (``03_2_vlm.md`` -> chapter ``03``);
parts are concatenated in file-name order.

Usage::

    python tools/assemble_notebooks.py            # every chapter, executed
    python tools/assemble_notebooks.py 03 05      # some chapters
    python tools/assemble_notebooks.py --part notebooks/parts/03_2_vlm.md
        # execute one part alone (into a temporary notebook) to check it
    python tools/assemble_notebooks.py --no-execute 03
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
PARTS = ROOT / "notebooks" / "parts"
OUT = ROOT / "notebooks"

CHAPTERS = {
    "01": "01_introduction",
    "02": "02_methodology",
    "03": "03_mathematical_model",
    "04": "04_verification_validation",
    "05": "05_application",
    "06": "06_conclusions",
    "A": "appendix_a_three_view",
    "B": "appendix_b_strip_properties",
    "C": "appendix_c_geometry",
    "D": "appendix_d_weight_balance",
    "E": "appendix_e_aerodynamics",
    "F": "appendix_f_rcam",
    "G": "appendix_g_longitudinal",
}

KERNELSPEC = {"display_name": "Python 3", "language": "python", "name": "python3"}


def parts_of(key: str) -> list[Path]:
    return sorted(p for p in PARTS.glob(f"{key}_*.md"))


def read_part(path: Path) -> nbformat.NotebookNode:
    return jupytext.read(path, fmt="md:myst")


def assemble(paths: list[Path]) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = KERNELSPEC
    nb.metadata["language_info"] = {"name": "python"}
    for path in paths:
        part = read_part(path)
        for cell in part.cells:
            cell.metadata.pop("jupytext", None)
            nb.cells.append(cell)
    for i, cell in enumerate(nb.cells):  # stable ids keep diffs small
        cell["id"] = f"c{i:03d}"
    return nb


def execute(nb: nbformat.NotebookNode, timeout: int = 900) -> nbformat.NotebookNode:
    # headless: the live ipywidgets cells create no widgets (vcwing.interactive)
    os.environ.setdefault("VCWING_STATIC_BUILD", "1")
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                            resources={"metadata": {"path": str(OUT)}})
    client.execute()
    return nb


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("chapters", nargs="*", help="chapter keys (default: all with parts)")
    ap.add_argument("--part", type=Path, help="execute a single part file alone")
    ap.add_argument("--no-execute", action="store_true")
    args = ap.parse_args(argv)

    if args.part:
        nb = execute(assemble([args.part.resolve()]))
        out = Path(tempfile.gettempdir()) / (args.part.stem + ".ipynb")
        nbformat.write(nb, out)
        print(f"executed {args.part} -> {out}")
        return 0

    keys = args.chapters or [k for k in CHAPTERS if parts_of(k)]
    for key in keys:
        if key not in CHAPTERS:
            sys.exit(f"unknown chapter key {key!r}; valid: {', '.join(CHAPTERS)}")
        paths = parts_of(key)
        if not paths:
            print(f"{key}: no parts, skipped")
            continue
        t0 = time.perf_counter()
        nb = assemble(paths)
        if not args.no_execute:
            execute(nb)
        out = OUT / f"{CHAPTERS[key]}.ipynb"
        nbformat.write(nb, out)
        print(f"{key}: {len(paths)} parts -> {out.relative_to(ROOT)} "
              f"({time.perf_counter() - t0:.1f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
