"""Every Markdown page of the repository: each link resolves to a file
inside the repository (and each #anchor to a heading of its page), and no
page tells how it was written ("issue 4", "this work", "HEAD before", a
brief outside the repository, an uncommitted state) instead of describing
the project as it is.

Usage: check_docs.py SOURCE_DIR [--pending FILE]
  exit 1, listing every finding as FILE:LINE: 'TEXT' what. --pending names
  findings that are known and owed a fix, one "FILE 'TEXT'" a line: those
  are reported but pass, and one that is no longer found fails, so that the
  list shrinks as the pages are mended.
"""

import os
import re
import subprocess
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
HTML_LINK = re.compile(r"(?:href|src)=\"([^\"]+)\"")
# What a page about the project has no reason to say.
WORDING = [
    (re.compile(r"\bissue[s]? #?\d+", re.I), "cites an issue: say what the project does instead"),
    (re.compile(r"\bthe issue's\b", re.I), "cites an issue: say what the project does instead"),
    (re.compile(r"\bthis work\b", re.I), "speaks of the work that wrote it"),
    (re.compile(r"\bHEAD before\b|\bat HEAD\b", re.I), "speaks of a commit before the page, not of the project"),
    (re.compile(r"\+?\buncommitted\b", re.I), "records an uncommitted state: record a clean commit"),
    (re.compile(r"\.\./shared/|\bshared/brief\b"), "points outside the repository"),
    (re.compile(r"<xilight>"), "a placeholder where the repository's address belongs"),
]


def pages(root):
    try:
        listed = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard", "*.md"],
                                capture_output=True, text=True, check=True).stdout.split()
        return sorted(listed)
    except (OSError, subprocess.CalledProcessError):  # not a checkout: every page below the root
        found = []
        for folder, subfolders, files in os.walk(root):
            subfolders[:] = [d for d in subfolders if not d.startswith((".", "build"))]
            found += [os.path.relpath(os.path.join(folder, f), root) for f in files if f.endswith(".md")]
        return sorted(found)


def slug(heading):
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    found, fenced = set(), False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced and line.startswith("#"):
            found.add(slug(line.lstrip("#")))
    return found


def check_page(root, page):
    findings, fenced = [], False
    path = os.path.realpath(os.path.join(root, page))
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if line.startswith("```"):
            fenced = not fenced
        for pattern, why in WORDING:
            if pattern.search(line):
                findings.append((page, number, pattern.search(line).group(0), why))
        if fenced:
            continue
        for target in LINK.findall(line) + HTML_LINK.findall(line):
            if re.match(r"[a-z]+:", target) and not target.startswith("file:"):
                continue  # a web address
            file_part, _, anchor = target.partition("#")
            resolved = os.path.realpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if os.path.commonpath([resolved, os.path.realpath(root)]) != os.path.realpath(root):
                findings.append((page, number, target, "a link that leads outside the repository"))
            elif not os.path.exists(resolved):
                findings.append((page, number, target, "a link to no file"))
            elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                findings.append((page, number, target, f"a link to no heading '#{anchor}'"))
    return findings


def main():
    root = sys.argv[1]
    pending = []
    if len(sys.argv) > 3 and sys.argv[2] == "--pending":
        for line in open(sys.argv[3], encoding="utf-8"):
            if line.strip() and not line.startswith("#"):
                page, _, text = line.strip().partition(" ")
                pending.append((page, text.strip("'")))
    checked = pages(root)
    findings = [f for page in checked for f in check_page(root, page)]
    failures, failing_pages = 0, set()
    for page, number, text, why in findings:
        owed = (page, text) in pending
        if owed:
            pending.remove((page, text))
        else:
            failures += 1
            failing_pages.add(page)
        print(f"{'pending: ' if owed else 'FAIL: '}{page}:{number}: '{text}': {why}")
    for page, text in pending:
        failures += 1
        print(f"FAIL: {page}: '{text}' is listed as pending but no longer found: take it off the list")
    print(f"{len(checked) - len(failing_pages)} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
