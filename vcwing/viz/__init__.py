"""Figures and display tables of the book, one module per topic.

Notebook cells stay short: a cell calls one function here, which computes with the
core modules and returns a matplotlib ``Figure`` (or a pandas ``DataFrame``/``Styler``
for a table).  Figures are captioned and numbered like the dissertation
("Figure 4.1: ..."), every axis carries its unit.

Modules: ``camber``, ``vlm``, ``structure``, ``aeroelastic``, ``roll``, ``tables``.
"""
