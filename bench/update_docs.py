#!/usr/bin/env python3
"""Copies measured figures from bench/results/ into the documentation pages (docs/*.md), so that
they show the scripts' real output (never hand-typed figures). A block

    <!-- results: NAME -->
    ...
    <!-- end results -->

is replaced by the content of bench/results/NAME: a code block for .txt output, the Markdown table
lines of profile output and .md output as they are. Usage: bench/update_docs.py (from anywhere)."""
import pathlib, re, sys

repo = pathlib.Path(__file__).resolve().parent.parent

def block(m):
    name = m.group(1)
    src = repo / "bench" / "results" / name
    if not src.exists():
        sys.exit(f"update_docs: {src} not found (run the benchmark that writes it first)")
    body = src.read_text().rstrip("\n")
    if name.startswith("profile_"):  # the table and the figures under it, Markdown as printed
        lines = body.splitlines()
        body = "\n".join(lines[3:]) if len(lines) > 3 else body  # drop the title lines (said in the text)
        return f"<!-- results: {name} -->\n{body}\n<!-- end results -->"
    if name.endswith(".md"):  # Markdown output, as printed
        return f"<!-- results: {name} -->\n{body}\n<!-- end results -->"
    return f"<!-- results: {name} -->\n```\n{body}\n```\n<!-- end results -->"

changed = 0
for page in sorted((repo / "docs").glob("*.md")):
    text = page.read_text()
    new = re.sub(r"<!-- results: (\S+) -->\n.*?<!-- end results -->", block, text, flags=re.S)
    if new != text:
        tmp = page.with_suffix(".md.tmp")
        tmp.write_text(new)
        tmp.replace(page)
        print(f"update_docs: {page.relative_to(repo)} updated")
        changed += 1
if not changed:
    print("update_docs: nothing to change")
