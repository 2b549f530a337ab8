#!/usr/bin/env python3
"""Checks that a report is well formed and self-contained.

Usage: check_html.py REPORT.html
Exit 0 if every element is closed in order (void elements excepted), the page has
no script and refers to nothing outside itself; else prints the problems, exit 1.
The one exception: an <a download="NAME.svg|NAME.csv"> may link a data: URI of
image/svg+xml or text/csv (a plot's downloads), percent-encoded; the SVG must parse
as XML, stand alone (xmlns, a <title>) and hold no script or reference itself, and
the CSV must parse with every row as long as its header.
"""
import csv
import io
import re
import sys
import urllib.parse
import xml.etree.ElementTree as ET
from html.parser import HTMLParser

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}
DOWNLOADS = {"image/svg+xml": ".svg", "text/csv": ".csv"}
# What the report leaves unencoded in a data: URI (RFC 3986 unreserved and a few sub-delimiters).
PLAIN = re.compile(r"[A-Za-z0-9\-._~!$'()*+,;=:@/?%]*")
SVG = "{http://www.w3.org/2000/svg}"


def svg_problems(data):
    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        return [f"the SVG does not parse: {e}"]
    problems = []
    if root.tag != SVG + "svg":
        problems.append(f"the SVG's root is {root.tag}, not an <svg> in the SVG namespace")
    if root.find(SVG + "title") is None or not (root.find(SVG + "title").text or "").strip():
        problems.append("the SVG has no <title>")
    if not root.get("font-family"):
        problems.append("the SVG names no font")
    for e in root.iter():
        if e.tag in (SVG + "script", SVG + "foreignObject"):
            problems.append(f"<{e.tag}> in the SVG")
        for name, value in e.attrib.items():
            if name.startswith("on"):
                problems.append(f"event handler attribute {name} in the SVG")
            if name.endswith("href") and not value.startswith("#"):
                problems.append(f"external reference {name}={value!r} in the SVG")
    return problems


def csv_problems(data):
    try:
        rows = list(csv.reader(io.StringIO(data.decode("utf-8"), newline="")))
    except (UnicodeDecodeError, csv.Error) as e:
        return [f"the CSV does not parse: {e}"]
    if not rows:
        return ["the CSV has no header"]
    return [f"CSV row {i + 1} has {len(r)} fields, the header {len(rows[0])}" for i, r in enumerate(rows) if len(r) != len(rows[0])][:3]


class Checker(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack = []
        self.problems = []

    def where(self):
        line, col = self.getpos()
        return f"{line}:{col}"

    def check_attributes(self, tag, attrs):
        for name, value in attrs:
            if name.startswith("on"):
                self.problems.append(f"{self.where()}: event handler attribute {name} on <{tag}>")
            if name in ("src", "href", "xlink:href") and value and not value.startswith("#"):
                if tag == "a" and name == "href" and value.startswith("data:") and self.check_download(attrs, value):
                    continue
                self.problems.append(f"{self.where()}: external reference {name}={value[:80]!r} on <{tag}>")

    def check_download(self, attrs, value):
        """True if value is a plot's download on an <a download>; its problems are reported."""
        meta, comma, payload = value[5:].partition(",")
        media_type = meta.split(";")[0].strip().lower()
        names = [v for n, v in attrs if n == "download"]
        if not comma or media_type not in DOWNLOADS or not names:
            return False
        where = self.where()
        name = names[0] or ""
        if not name.endswith(DOWNLOADS[media_type]) or re.search(r"[/\\\x00-\x1f]", name) or name.startswith("."):
            self.problems.append(f"{where}: download name {name!r} for {media_type}")
        if not PLAIN.fullmatch(payload):
            self.problems.append(f"{where}: unencoded characters in the data: URI of {name!r}")
        data = urllib.parse.unquote_to_bytes(payload)
        found = svg_problems(data) if media_type == "image/svg+xml" else csv_problems(data)
        self.problems.extend(f"{where}: {name}: {p}" for p in found)
        return True

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            self.problems.append(f"{self.where()}: <script> element")
        self.check_attributes(tag, attrs)
        if tag not in VOID:
            self.stack.append((tag, self.where()))

    def handle_startendtag(self, tag, attrs):
        self.check_attributes(tag, attrs)

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack:
            self.problems.append(f"{self.where()}: </{tag}> without an open element")
            return
        open_tag, at = self.stack.pop()
        if open_tag != tag:
            self.problems.append(f"{self.where()}: </{tag}> closes <{open_tag}> opened at {at}")


def main():
    with open(sys.argv[1], encoding="utf-8") as f:  # raises on invalid UTF-8
        text = f.read()
    if not text.startswith("<!DOCTYPE html>"):
        print("missing <!DOCTYPE html>")
        return 1
    checker = Checker()
    checker.feed(text)
    checker.close()
    for tag, at in checker.stack:
        checker.problems.append(f"<{tag}> opened at {at} is never closed")
    for problem in checker.problems[:20]:
        print(problem)
    return 1 if checker.problems else 0


if __name__ == "__main__":
    sys.exit(main())
