#!/usr/bin/env python3
"""PointGI.Docs.Properties: the property reference (docs/properties.md) against
the ServerManager XML (Plugin/Representation/PointGI.xml).

Every property of the PointGIRepresentation proxy that a user can set (not
panel_visibility="never", not information_only) must have a row in the table
whose first cell names it in backticks, and the row's default cell must match
the XML's default_values: numbers (pi allowed; thousands separators allowed
for one-element properties), vectors as comma-separated numbers, on/off for
boolean properties, the entry text for enumerations, the text for strings,
(empty) for an empty string. Every row must name a property of the proxy.

Usage: check_properties.py [--docs DIR] [--xml FILE]
(defaults: docs/ and Plugin/Representation/PointGI.xml of this checkout; the
environment variables POINTGI_DOCS_DIR and POINTGI_XML do the same).
Prints FAILED and exits 1 on any mismatch.
"""
import argparse
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def xml_properties(xml_path):
    tree = ET.parse(xml_path)
    proxy = None
    for p in tree.iter("RepresentationProxy"):
        if p.get("name") == "PointGIRepresentation":
            proxy = p
    if proxy is None:
        raise SystemExit("FAILED: no RepresentationProxy PointGIRepresentation in %s" % xml_path)
    props = {}
    for p in proxy:
        if not p.tag.endswith("Property") or p.tag == "InputProperty":
            continue
        enum = p.find("EnumerationDomain")
        props[p.get("name")] = {
            "tag": p.tag,
            "default": p.get("default_values"),
            "elements": int(p.get("number_of_elements", "1")),
            "settable": p.get("panel_visibility") != "never" and p.get("information_only") != "1",
            "boolean": p.find("BooleanDomain") is not None,
            "enum": {e.get("value"): e.get("text") for e in enum.findall("Entry")} if enum is not None else None,
        }
    return props


def table_rows(md_path):
    """(line number, cells) of every table row whose first cell starts with a backticked name."""
    rows = []
    with open(md_path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if not s.startswith("|"):
                continue
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", s.strip("|"))]
            m = re.match(r"^`([A-Za-z0-9_]+)`", cells[0]) if cells else None
            if m:
                rows.append((n, m.group(1), cells))
    return rows


def parse_numbers(text, elements):
    t = text.strip()
    if elements == 1:
        t = re.sub(r"(?<=\d),(?=\d{3}\b)", "", t)
    parts = [p for p in re.split(r"[,\s]+", t) if p]
    out = []
    for p in parts:
        if p.lower() == "pi":
            out.append(math.pi)
        else:
            out.append(float(p))
    return out


def matches(prop, cell):
    d = prop["default"] if prop["default"] is not None else ""
    cell = cell.strip()
    if prop["enum"] is not None:
        want = prop["enum"].get(d.strip())
        return cell == want, want
    if prop["boolean"]:
        want = "on" if d.strip() == "1" else "off"
        return cell == want, want
    if prop["tag"] == "StringVectorProperty":
        want = "(empty)" if d == "" else d
        return cell.strip("`") == want, want
    try:
        got = parse_numbers(cell, prop["elements"])
    except ValueError:
        return False, d
    want = [float(x) for x in d.split()]
    if len(got) != len(want):
        return False, d
    ok = all(math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) for a, b in zip(got, want))
    return ok, d


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--docs", default=os.environ.get("POINTGI_DOCS_DIR", os.path.join(ROOT, "docs")))
    ap.add_argument("--xml", default=os.environ.get("POINTGI_XML",
                                                    os.path.join(ROOT, "Plugin", "Representation", "PointGI.xml")))
    a = ap.parse_args()
    md = os.path.join(a.docs, "properties.md")
    props = xml_properties(a.xml)
    rows = table_rows(md)
    errors = []
    seen = {}
    for n, name, cells in rows:
        if name not in props:
            errors.append("%s:%d: `%s` is not a property of PointGIRepresentation in %s" % (md, n, name, a.xml))
            continue
        if name in seen:
            errors.append("%s:%d: `%s` has a second row (first at line %d)" % (md, n, name, seen[name]))
            continue
        seen[name] = n
        if not props[name]["settable"]:
            continue
        if len(cells) < 4:
            errors.append("%s:%d: `%s`: the row has no default column" % (md, n, name))
            continue
        ok, want = matches(props[name], cells[3])
        if not ok:
            errors.append("%s:%d: `%s`: default '%s' in the docs, the XML says '%s'" % (md, n, name, cells[3], want))
    settable = [k for k, v in props.items() if v["settable"]]
    for name in settable:
        if name not in seen:
            errors.append("%s: `%s` (settable, in %s) has no row in the table" % (md, name, a.xml))
    print("checked %d settable properties of %s against %d rows of %s" % (len(settable), a.xml, len(rows), md))
    for e in errors:
        print("FAILED: " + e)
    if errors:
        return 1
    print("OK: every settable property is in the table with the XML's default")
    return 0


if __name__ == "__main__":
    sys.exit(main())
