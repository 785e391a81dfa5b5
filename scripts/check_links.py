#!/usr/bin/env python3
"""Checks that the repository stands alone: every markdown link in README.md and docs/*.md
resolves to a file in the repository, every docs/ path cited anywhere exists, every
"docs/design.md: <name>" citation names a section of docs/design.md ("## Title [name]"), every
'docs/<page>.md, "Title"' or 'README, "Title"' citation names a heading of that page (or a
paragraph that opens with the title, as "Exit codes:" or "**Input limits.**"), and nothing cites
material outside the repository. Prints each problem and exits 1 if there is
one, else prints a summary line and exits 0.

Usage: scripts/check_links.py [repository root]
"""
import os
import re
import subprocess
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The team's material that a clone does not have (spelled in pieces, so that this file does
# not match itself).
OUTSIDE = re.compile("|".join(["DESIGN" + r" section", "DESIGN" + r"\.md", "EXAMPLES" + r"\.md",
                               r"\.\." + "/shared", "/wo" + "rk/"]))


# 'docs/results.md, "KUKA iiwa"', also as a C++ string (\"...\") or broken over comment lines.
TITLED = re.compile(r'(docs/[\w-]+\.md|README(?:\.md)?),(?:\s|//|#)*\\?"([^"\\]+)\\?"')


def normalised(title):
    """Lower case, without backticks, comment markers and repeated blanks."""
    return " ".join(re.sub(r"//|#|`", " ", title).split()).lower()


def titles(page, cache={}):
    """The headings of `page` (without their [name]) and the titles its paragraphs open with."""
    if page not in cache:
        with open(os.path.join(ROOT, page), encoding="utf-8") as f:
            text = f.read()
        headings = [normalised(re.sub(r"\s*\[[a-z-]+\]\s*$", "", h))
                    for h in re.findall(r"^#+\s+(.*)$", text, re.M)]
        openings = [normalised(t) for t in
                    re.findall(r"^\s*(?:[-*]\s+)?(?:\*\*)?([^\n*:.]+?)(?:\*\*|:|\.)", text, re.M)]
        cache[page] = (headings, set(openings))
    return cache[page]


def names_a_section(page, title):
    """True if `title` begins one of `page`'s headings, or is what one of its paragraphs opens
    with. A title cut short by a line break in a C++ string ("Input " "limits") still matches."""
    headings, openings = titles(page)
    title = normalised(title)
    return bool(title) and (any(h.startswith(title) for h in headings) or title in openings)


def tracked_files():
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    if out.returncode == 0 and out.stdout.strip():
        return out.stdout.split()
    files = []
    for d, _, names in os.walk(ROOT):
        if "/.git" in d or "/build" in d:
            continue
        files += [os.path.relpath(os.path.join(d, n), ROOT) for n in names]
    return files


def main():
    problems = []
    files = [f for f in tracked_files() if not f.endswith((".png", ".svg", ".so", ".csv"))]
    with open(os.path.join(ROOT, "docs", "design.md")) as f:
        sections = set(re.findall(r"^## .*\[([a-z-]+)\]$", f.read(), re.M))
    links = cited = 0
    for name in files:
        path = os.path.join(ROOT, name)
        if not os.path.isfile(path):
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if OUTSIDE.search(line):
                problems.append("%s:%d cites material outside the repository: %s"
                                % (name, n, line.strip()))
        if name.endswith(".md"):
            for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
                if "://" in target:
                    continue
                links += 1
                if not os.path.exists(os.path.normpath(os.path.join(os.path.dirname(path), target))):
                    problems.append("%s: broken link (%s)" % (name, target))
        if name == "scripts/check_links.py":
            continue  # its own patterns are not citations
        for target in re.findall(r"(?<![\w/.])(docs/[\w./-]*\w)", text):
            cited += 1
            if not os.path.exists(os.path.join(ROOT, target)):
                problems.append("%s: cites %s, which does not exist" % (name, target))
        for section in re.findall(r"docs/design\.md:\s*(?://\s*|#\s*)?([a-z-]+)", text):
            if section not in sections:
                problems.append("%s: cites docs/design.md: %s, not a section of it" % (name, section))
        for more in re.findall(r"docs/design\.md:\s*[a-z-]+((?:,\s*[a-z-]+)+)", text):
            for section in re.findall(r"[a-z-]+", more):
                if section not in sections:
                    problems.append("%s: cites docs/design.md: %s, not a section of it" % (name, section))
        for page, title in TITLED.findall(text):
            page = "README.md" if page.startswith("README") else page
            if not os.path.isfile(os.path.join(ROOT, page)):
                continue  # reported above as a missing docs/ path
            cited += 1
            if not names_a_section(page, title):
                problems.append('%s: cites %s, "%s", not a heading or paragraph of it'
                                % (name, page, title.strip()))
    for p in problems:
        print(p)
    print("check_links: %d files, %d markdown links, %d docs/ citations, %d problems"
          % (len(files), links, cited, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
