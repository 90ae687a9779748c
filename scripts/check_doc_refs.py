#!/usr/bin/python3
"""Fails on any documentation reference in the repository that does not resolve.

The rules are those of docs/conventions.md §6:
  * `docs/<file>.md` must be a file of the repository;
  * `docs/<file>.md §N[.M]` (also `§A, §B` lists and `§A-B` ranges) must name numbered headings
    of that file; `docs/<file>.md#slug` must name a heading by its GitHub anchor;
  * every other upper-case `<NAME>.md` a file mentions (a README, a background note) must be a
    file of the repository (relative to the root or to the mentioning file), so notes that live
    outside the repository are caught; lower-case names are generated outputs (report.md);
  * no path outside the repository (a parent-directory path into a workspace, the dissertation's
    file) and no issue-tracker words ("issue" and a number).

Usage: check_doc_refs.py [REPO_ROOT]   (default: the parent of this script's directory)
       check_doc_refs.py --self-test  (plants known problems in a temporary tree)
Prints `file:line: problem` for each problem and exits 1 if there is any. Python 3 stdlib only.
"""

import bisect
import os
import re
import subprocess
import sys

# Directories that hold build products or generated output, never sources.
SKIP_DIRS = {".git", "out", "node_modules", "__pycache__"}
SKIP_DIR_PREFIXES = ("build",)
BINARY_EXTENSIONS = {".png", ".jpg", ".jpeg", ".gif", ".pdf", ".ico", ".gz", ".zip", ".bin"}

SECTION = r"\d+(?:\.\d+)*"
# Between a file and its sections: spaces, a closing backtick, and the comment leaders of a
# wrapped comment line.
GAP = r"(?:\s|`|//+|#+(?=\s)|\*(?=\s))*"
ONE = r"§\s*" + SECTION + r"(?:\s*[-–]\s*" + SECTION + r")?"
# `docs/x.md` followed by an optional anchor or section list.
DOC_REF = re.compile(
    r"(?<![\w./-])(docs/[\w./-]+?\.md)"
    r"(?:#([\w-]+)|(" + GAP + ONE + r"(?:\s*(?:,|and)" + GAP + ONE + r")*))?"
)
SECTION_NUMBER = re.compile(SECTION)
# Any other mention of a note-style markdown file (an upper-case name such as a README or a
# background note). Lower-case names are generated outputs (report.md) and are not checked;
# upper-case placeholders of usage lines are allowed.
MD_NAME = re.compile(r"(?<![\w./-])((?:[\w.-]+/)*[A-Z][A-Z0-9_]*\.md)\b")
PLACEHOLDERS = {"FILE.md", "PATH.md", "OUT.md", "DIR.md", "NAME.md"}
URL = re.compile(r"[a-z][a-z0-9+.-]*://\S+", re.IGNORECASE)
# Built from pieces so that this file does not match its own patterns.
OUTSIDE = [
    (re.compile(r"\.\./" + "shared"), "path outside the repository"),
    (re.compile("dissertation" + r"\.md"), "the dissertation is cited by its reference, not a file"),
    (re.compile(r"seed/" + "dissertation"), "the dissertation is cited by its reference, not a file"),
    (re.compile(r"/work/" + r"(?:shared|wt|main)\b"), "path outside the repository"),
]
TRACKER = re.compile(r"\b[Ii]ssues?\s*#?\s*\d+\b")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def tracked_files(root):
    try:
        out = subprocess.run(
            ["git", "-C", root, "ls-files", "-z"],
            check=True,
            capture_output=True,
        ).stdout
        files = [f for f in out.decode("utf-8").split("\0") if f]
        return [f for f in files if os.path.isfile(os.path.join(root, f))]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for dirpath, dirnames, filenames in os.walk(root):
            dirnames[:] = [
                d for d in dirnames if d not in SKIP_DIRS and not d.startswith(SKIP_DIR_PREFIXES)
            ]
            for name in filenames:
                files.append(os.path.relpath(os.path.join(dirpath, name), root))
        return files


def github_slug(text):
    """GitHub's heading anchor: lower case, punctuation other than '-' and '_' dropped, spaces as
    hyphens (markdown emphasis and code marks are punctuation)."""
    text = re.sub(r"[^\w\- ]", "", text.strip().lower())
    return text.replace(" ", "-")


def headings(path):
    """Section numbers and anchors of a markdown file, outside fenced code blocks."""
    numbers, slugs = set(), set()
    fenced = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.lstrip().startswith("```"):
                fenced = not fenced
                continue
            m = HEADING.match(line) if not fenced else None
            if not m:
                continue
            title = m.group(2)
            n = re.match(r"(" + SECTION + r")\.?(?:\s|$)", title)
            if n:
                numbers.add(n.group(1))
            slugs.add(github_slug(title))
    return numbers, slugs


def read_text(path):
    if os.path.splitext(path)[1].lower() in BINARY_EXTENSIONS:
        return None
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (UnicodeDecodeError, OSError):
        return None
    return None if "\0" in text else text


def check(root):
    files = tracked_files(root)
    file_set = set(files)
    this_script = os.path.relpath(os.path.abspath(__file__), root)
    heading_cache = {}
    problems = []

    def doc_headings(doc):
        if doc not in heading_cache:
            heading_cache[doc] = headings(os.path.join(root, doc))
        return heading_cache[doc]

    for rel in sorted(files):
        if rel == this_script:
            continue
        text = read_text(os.path.join(root, rel))
        if text is None:
            continue
        line_starts = [0] + [i + 1 for i, c in enumerate(text) if c == "\n"]

        def where(offset):
            lineno = bisect.bisect_right(line_starts, offset)
            return f"{rel}:{lineno}"

        for pattern, why in OUTSIDE:
            for m in pattern.finditer(text):
                problems.append(f"{where(m.start())}: {why}: {m.group(0)}")
        for m in TRACKER.finditer(text):
            problems.append(f"{where(m.start())}: issue-tracker reference '{m.group(0)}'")
        # URLs are blanked (same length, so offsets keep their lines).
        no_urls = URL.sub(lambda u: " " * len(u.group(0)), text)
        cited = set()
        for ref in DOC_REF.finditer(no_urls):
            doc, anchor, sections = ref.group(1), ref.group(2), ref.group(3)
            cited.add(ref.start(1))
            at = where(ref.start(1))
            if doc not in file_set:
                problems.append(f"{at}: {doc} is not a file of the repository")
                continue
            numbers, slugs = doc_headings(doc)
            if anchor and anchor not in slugs:
                problems.append(f"{at}: {doc} has no heading with anchor #{anchor}")
            for number in SECTION_NUMBER.findall(sections or ""):
                if number not in numbers:
                    problems.append(f"{at}: {doc} has no section §{number}")
        for md in MD_NAME.finditer(no_urls):
            if md.start(1) in cited:
                continue
            name = md.group(1)
            if os.path.basename(name) in PLACEHOLDERS:
                continue
            local = os.path.normpath(os.path.join(os.path.dirname(rel), name))
            if name not in file_set and local not in file_set:
                problems.append(f"{where(md.start(1))}: {name} is not a file of the repository")
    return problems


SELF_TEST_FILES = {
    "docs/guide.md": "# Guide\n\n## 1 Start\n\n### 1.2 Detail\n\n## Plain heading\n",
    "good.cpp": "// docs/guide.md §1, §1.2 and docs/guide.md#plain-heading; docs/guide.md\n"
    "// wrapped: docs/guide.md\n// §1.2-1.2\n",
    "bad.cpp": "// docs/guide.md §3\n// docs/missing.md\n// docs/guide.md#nope\n"
    "// see NOTES.md\n// ../" + "shared/x\n// issue " + "13\n// docs/guide.md §1.2-4\n"
    "// see `docs/guide.md`\n// §9\n",
}
SELF_TEST_EXPECTED = [
    "bad.cpp:1: docs/guide.md has no section §3",
    "bad.cpp:2: docs/missing.md is not a file of the repository",
    "bad.cpp:3: docs/guide.md has no heading with anchor #nope",
    "bad.cpp:4: NOTES.md is not a file of the repository",
    "bad.cpp:5: path outside the repository",
    "bad.cpp:6: issue-tracker reference",
    "bad.cpp:7: docs/guide.md has no section §4",
    "bad.cpp:8: docs/guide.md has no section §9",
]


def self_test():
    """Runs the checker on a small tree with known problems: every one must be found, and the
    good file must give none."""
    import tempfile

    with tempfile.TemporaryDirectory() as root:
        for rel, text in SELF_TEST_FILES.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)
        problems = check(root)
    missing = [e for e in SELF_TEST_EXPECTED if not any(p.startswith(e) for p in problems)]
    extra = [p for p in problems if not any(p.startswith(e) for e in SELF_TEST_EXPECTED)]
    for m in missing:
        print(f"self-test: not detected: {m}")
    for x in extra:
        print(f"self-test: false alarm: {x}")
    if missing or extra:
        return 1
    print("self-test: every planted problem found, no false alarm")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(__file__))
    root = os.path.abspath(root)
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} broken documentation reference(s); rules: docs/conventions.md §6")
        return 1
    print("documentation references: all resolve")
    return 0


if __name__ == "__main__":
    sys.exit(main())
