#!/usr/bin/env python3
"""Tests of the docs tests: plant one fault in a copy, run the checker, pass only
when the checker fails on the expected message.

Usage: plant_fault.py FAULT [--root DIR] [--tmp DIR]

FAULT is one of
  broken-link       docs/user-guide.md gains a link to a file that does not exist
  broken-anchor     README.md gains a link to a heading docs/speed.md does not have
  broken-image      README.md's picture points to a missing PNG
  property-default  the XML's default of GIBounces changes (3 -> 4)
  property-missing  the row of GIVPLs leaves docs/properties.md
  property-extra    docs/properties.md gains a row for a property the XML lacks

The copy is a directory whose top-level entries are symbolic links to DIR's
(default: this checkout), except the files the fault changes, which are copies.
Prints CAUGHT and exits 0 when the checker fails as expected; prints FAILED and
exits 1 when it passes or fails for another reason.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
XML = os.path.join("Plugin", "Representation", "PointGI.xml")


def mirror(root, tmp, copies):
    """tmp/ mirrors root/ by symlinks; the paths in copies (files, or the docs/
    directory) are real copies that a fault may change."""
    for name in os.listdir(root):
        if name == ".git":
            continue
        if any(c == name or c.startswith(name + os.sep) for c in copies):
            continue
        os.symlink(os.path.join(root, name), os.path.join(tmp, name))
    for c in copies:
        src, dst = os.path.join(root, c), os.path.join(tmp, c)
        # Parent directories of a copied file: symlink their other entries.
        parts = c.split(os.sep)
        for i in range(1, len(parts)):
            d = os.path.join(tmp, *parts[:i])
            if not os.path.isdir(d):
                os.makedirs(d)
                s = os.path.join(root, *parts[:i])
                for name in os.listdir(s):
                    if name != parts[i]:
                        os.symlink(os.path.join(s, name), os.path.join(d, name))
        if os.path.isdir(src):
            shutil.copytree(src, dst)
        else:
            shutil.copy2(src, dst)


def edit(path, fn):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    new = fn(text)
    if new == text:
        raise SystemExit("FAILED: the fault could not be planted in %s" % path)
    with open(path, "w", encoding="utf-8") as f:
        f.write(new)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fault")
    ap.add_argument("--root", default=ROOT)
    ap.add_argument("--tmp", default=None)
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    base = a.tmp or tempfile.gettempdir()
    os.makedirs(base, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="pointgi-docs-%s-" % a.fault, dir=base)
    links = [sys.executable, os.path.join(HERE, "check_links.py"), "--root", tmp]
    props = [sys.executable, os.path.join(HERE, "check_properties.py"),
             "--docs", os.path.join(tmp, "docs"), "--xml", os.path.join(tmp, XML)]
    try:
        if a.fault == "broken-link":
            mirror(root, tmp, ["README.md", "docs"])
            edit(os.path.join(tmp, "docs", "user-guide.md"),
                 lambda t: t + "\nSee [the missing page](no-such-page.md).\n")
            cmd, expect = links, r"FAILED: docs/user-guide\.md:\d+: \(no-such-page\.md\): no such file"
        elif a.fault == "broken-anchor":
            mirror(root, tmp, ["README.md", "docs"])
            edit(os.path.join(tmp, "README.md"),
                 lambda t: t + "\n[Speed](docs/speed.md#no-such-heading)\n")
            cmd, expect = links, r"FAILED: README\.md:\d+: .*no heading '#no-such-heading'"
        elif a.fault == "broken-image":
            mirror(root, tmp, ["README.md", "docs"])
            edit(os.path.join(tmp, "README.md"),
                 lambda t: re.sub(r"(!\[[^\]]*\]\([^)]*?)\.png\)", r"\1-missing.png)", t, count=1))
            cmd, expect = links, r"FAILED: README\.md:\d+: .*-missing\.png\): no such file"
        elif a.fault == "property-default":
            mirror(root, tmp, ["docs", XML])
            edit(os.path.join(tmp, XML),
                 lambda t: re.sub(r'(name="GIBounces"[^>]*?default_values=")3"', r'\g<1>4"', t, count=1, flags=re.S))
            cmd, expect = props, r"FAILED: .*`GIBounces`: default '3' in the docs, the XML says '4'"
        elif a.fault == "property-missing":
            mirror(root, tmp, ["docs", XML])
            edit(os.path.join(tmp, "docs", "properties.md"),
                 lambda t: re.sub(r"^\| `GIVPLs` \|.*\n", "", t, count=1, flags=re.M))
            cmd, expect = props, r"FAILED: .*`GIVPLs` \(settable, in .*\) has no row in the table"
        elif a.fault == "property-extra":
            mirror(root, tmp, ["docs", XML])
            edit(os.path.join(tmp, "docs", "properties.md"),
                 lambda t: t.replace("| `GIBounces` |", "| `GIBouncez` | Bounces | Indirect | 3 | | |\n| `GIBounces` |", 1))
            cmd, expect = props, r"FAILED: .*`GIBouncez` is not a property of PointGIRepresentation"
        else:
            print("FAILED: unknown fault '%s'" % a.fault)
            return 1
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        print(p.stdout, end="")
        if p.returncode == 0:
            print("FAILED: the checker passed with the planted fault '%s'" % a.fault)
            return 1
        if not re.search(expect, p.stdout):
            print("FAILED: the checker failed, but not on the expected message /%s/" % expect)
            return 1
        print("CAUGHT: the planted fault '%s' fails the checker as expected" % a.fault)
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
