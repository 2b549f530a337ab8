#!/usr/bin/env python3
"""Checks that a report is well formed and self-contained.

Usage: check_html.py REPORT.html
Exit 0 if every element is closed in order (void elements excepted), the page has
no script and refers to nothing outside itself; else prints the problems, exit 1.
"""
import sys
from html.parser import HTMLParser

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}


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
                self.problems.append(f"{self.where()}: external reference {name}={value!r} on <{tag}>")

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
