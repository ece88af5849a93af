"""The Markdown / HTML report of a flight, a demo or an evaluation (figures: ground_tools.report.figures and
ground_tools.report.evaluation_figures)."""

from __future__ import annotations

import html
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from mission.files import write_text_atomic


@dataclass(kw_only=True)
class ReportSection:
    heading: str
    paragraphs: list[str] = field(default_factory=list)
    table: tuple[list[str], list[list[str]]] | None = None  # (header, rows)
    figures: list[Path] = field(default_factory=list)


def fmt(value, digits: int = 3) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def write_report(out_dir: Path, title: str, sections: Sequence[ReportSection]) -> tuple[Path, Path]:
    """report.md and report.html in out_dir, figures linked by relative path."""
    out_dir.mkdir(parents=True, exist_ok=True)
    md = [f"# {title}", ""]
    body = [f"<h1>{html.escape(title)}</h1>"]
    for section in sections:
        md += [f"## {section.heading}", ""]
        body.append(f"<h2>{html.escape(section.heading)}</h2>")
        for paragraph in section.paragraphs:
            md += [paragraph, ""]
            body.append(f"<p>{html.escape(paragraph)}</p>")
        if section.table is not None:
            header, rows = section.table
            md += [markdown_table(header, rows), ""]
            body.append("<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>")
            body += [
                "<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>" for row in rows
            ]
            body.append("</table>")
        for figure in section.figures:
            rel = os.path.relpath(figure, out_dir)
            md += [f"![{Path(rel).stem}]({rel})", ""]
            body.append(f'<p><img src="{html.escape(rel)}" style="max-width:100%"></p>')
    style = (
        "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}"
    )
    page = (
        f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
        f"<style>{style}</style></head><body>" + "\n".join(body) + "</body></html>"
    )
    md_path, html_path = out_dir / "report.md", out_dir / "report.html"
    for path, text in ((md_path, "\n".join(md)), (html_path, page)):
        write_text_atomic(path, text)
    return md_path, html_path
