#!/usr/bin/env python3
"""PointGI.Docs.Links: every relative link in README.md and docs/*.md resolves.

A link [text](target) or ![alt](target) outside code blocks and code spans,
that is not a URL (http:, https:, mailto:), must name an existing file or
directory relative to the Markdown file that holds it; a #anchor (alone, or
after a .md target) must match a heading of the target file by GitHub's slug
rules: lowercase, punctuation other than - and _ removed, spaces to -, and
-1, -2, ... appended to repeated headings.

Usage: check_links.py [--root DIR]  (default: this checkout; the environment
variable POINTGI_DOCS_ROOT does the same). DIR holds README.md and docs/.
Prints FAILED and exits 1 on any broken link.
"""
import argparse
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")


def prose_lines(path):
    """(line number, text) of the lines outside fenced code blocks, code spans blanked."""
    fence = None
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            s = line.lstrip()
            m = re.match(r"(```+|~~~+)", s)
            if m:
                if fence is None:
                    fence = m.group(1)[0] * 3
                elif s.startswith(fence):
                    fence = None
                continue
            if fence is None:
                yield n, re.sub(r"`[^`]*`", "``", line)


def slug(heading):
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link in a heading: its text
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    seen = {}
    out = set()
    fence = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            s = line.lstrip()
            m = re.match(r"(```+|~~~+)", s)
            if m:
                fence = None if fence else m.group(1)[0]
                continue
            if fence:
                continue
            m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                base = slug(m.group(1))
                k = seen.get(base, 0)
                out.add(base if k == 0 else "%s-%d" % (base, k))
                seen[base] = k + 1
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.environ.get("POINTGI_DOCS_ROOT", ROOT))
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    files = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    errors = []
    count = 0
    cache = {}
    for md in files:
        if not os.path.isfile(md):
            errors.append("%s is missing" % md)
            continue
        for n, line in prose_lines(md):
            for m in LINK.finditer(line):
                target = m.group(1)
                if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I):
                    continue  # a URL
                count += 1
                where = "%s:%d: (%s)" % (os.path.relpath(md, root), n, target)
                path, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(md), path)) if path else md
                if not os.path.exists(dest):
                    errors.append("%s: no such file %s" % (where, os.path.relpath(dest, root)))
                    continue
                if anchor:
                    if not dest.endswith(".md") or not os.path.isfile(dest):
                        errors.append("%s: an anchor into a file that is not Markdown" % where)
                        continue
                    if dest not in cache:
                        cache[dest] = anchors(dest)
                    if anchor not in cache[dest]:
                        errors.append("%s: no heading '#%s' in %s" % (where, anchor, os.path.relpath(dest, root)))
    print("checked %d relative links in %d files under %s" % (count, len(files), root))
    for e in errors:
        print("FAILED: " + e)
    if errors:
        return 1
    print("OK: every relative link resolves")
    return 0


if __name__ == "__main__":
    sys.exit(main())
