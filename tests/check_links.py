#!/usr/bin/python3
"""The documentation's links and citations, checked against the repository.

    /usr/bin/python3 tests/check_links.py SOURCE_DIR     the self-test, then README.md, docs/, sources
    /usr/bin/python3 tests/check_links.py --self-test    the checker on fixtures in a temporary dir
                                                         (a clean one passes, each break is caught)

In README.md and docs/**/*.md:
  - every relative link and image `[text](path#anchor)` names an existing file, and its anchor a
    heading of the target (GitHub's slugs: lower case, punctuation dropped, spaces to hyphens,
    repeated headings suffixed -1, -2, ...); `(#anchor)` is a heading of the same page;
  - every repository path in backticks (`mps/...`, `scripts/...`, ...) exists, and every
    `path:LINE` citation names a line the file has;
  - README.md has at most 200 lines;
  - no line narrates the development: no "session N", no "issue N", no commit hash (7-40 hex
    digits with a digit and a letter), no `../shared`.
In the sources (mps/ compare/ foam_cases/ scripts/ tests/ scenes/):
  - a cited doc heading exists: `README "Heading"`, `README, "Heading"`, `docs/PAGE.md, "Heading"`
    (single or double quotes); a cited `docs/PAGE.md` exists; `path:LINE` names an existing line;
  - no `DESIGN.md` outside docs/ is cited, no `../shared`, no "session N".
Prints one `error: FILE:LINE: what` per problem and exits 1 if there is any.
"""
import os
import re
import sys
import tempfile

README_MAX_LINES = 200
SOURCE_DIRS = ("mps", "compare", "foam_cases", "scripts", "tests", "scenes")
SOURCE_EXT = (".cpp", ".hpp", ".h", ".py", ".sh", ".txt", ".json", "")
REPO_DIRS = ("mps/", "compare/", "foam_cases/", "scripts/", "tests/", "scenes/", "docs/", ".ci/")

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
BACKTICK = re.compile(r"`([^`]+)`")
PATH_LINE = re.compile(r"(?<![\w/.-])((?:mps|compare|foam_cases|scripts|tests|scenes|docs)/[\w./-]+\.\w+):(\d+)\b")
HEADING_CITE = re.compile(r"\b(README(?:\.md)?|docs/[\w/-]+\.md)\s*,?\s*(?:\"([^\"\n]+)\"|'([^'\n]+)')")
DOC_CITE = re.compile(r"(?<![\w/.-])(docs/[\w/-]+\.md)")
NARRATION = [
    (re.compile(r"\bsessions?\s+\d", re.I), "narrates the development (\"session N\")"),
    (re.compile(r"\bissues?\s+#?\d", re.I), "narrates the development (\"issue N\")"),
    (re.compile(r"\.\./shared"), "cites ../shared, outside the repository"),
]
HASH = re.compile(r"(?<![\w.-])(?=[0-9a-f]*[0-9])(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}(?![\w.-])")


def slug(heading):
    """GitHub's anchor for a heading's text."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link keeps its text
    text = text.strip().lower().replace("`", "")
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def headings(path):
    """The headings of a markdown file (outside fenced code), as written and as anchors."""
    titles, anchors, seen, fenced = [], set(), {}, False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.lstrip().startswith("```"):
                fenced = not fenced
                continue
            m = None if fenced else re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
            if not m:
                continue
            titles.append(m.group(2))
            s = slug(m.group(2))
            n = seen.get(s, 0)
            anchors.add(s if n == 0 else "%s-%d" % (s, n))
            seen[s] = n + 1
    return titles, anchors


def norm_title(t):
    return re.sub(r"\s+", " ", t.replace("`", "").strip().lower())


def line_count(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return sum(1 for _ in f)


def doc_files(root):
    out = [os.path.join(root, "README.md")] if os.path.exists(os.path.join(root, "README.md")) else []
    for d, _, files in os.walk(os.path.join(root, "docs")):
        out += [os.path.join(d, f) for f in sorted(files) if f.endswith(".md")]
    return out


def source_files(root):
    me = os.path.abspath(__file__)
    for top in SOURCE_DIRS:
        for d, dirs, files in os.walk(os.path.join(root, top)):
            dirs[:] = [x for x in dirs if x not in ("__pycache__",)]
            for f in sorted(files):
                p = os.path.join(d, f)
                if os.path.abspath(p) == me or os.path.splitext(f)[1] not in SOURCE_EXT:
                    continue
                if os.path.splitext(f)[1] == "" and not _is_text_script(p):
                    continue
                yield p


def _is_text_script(path):
    try:
        with open(path, "rb") as f:
            return f.read(2) == b"#!"
    except OSError:
        return False


class Checker:
    def __init__(self, root):
        self.root = os.path.abspath(root)
        self.errors = []
        self._headings = {}

    def error(self, path, lineno, what):
        self.errors.append("error: %s:%d: %s" % (os.path.relpath(path, self.root), lineno, what))

    def heading_set(self, path):
        if path not in self._headings:
            self._headings[path] = headings(path)
        return self._headings[path]

    def check_path_line(self, path, lineno, text):
        for m in PATH_LINE.finditer(text):
            target = os.path.join(self.root, m.group(1))
            if not os.path.isfile(target):
                self.error(path, lineno, "%s:%s: no such file" % (m.group(1), m.group(2)))
            elif int(m.group(2)) < 1 or int(m.group(2)) > line_count(target):
                self.error(path, lineno, "%s:%s: the file has %d lines" % (m.group(1), m.group(2), line_count(target)))

    def check_doc(self, path):
        here = os.path.dirname(path)
        fenced = False
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        if os.path.samefile(path, os.path.join(self.root, "README.md")) and len(lines) > README_MAX_LINES:
            self.error(path, len(lines), "README.md has %d lines, at most %d" % (len(lines), README_MAX_LINES))
        for i, line in enumerate(lines, 1):
            for rx, what in NARRATION:
                if rx.search(line):
                    self.error(path, i, what)
            for m in HASH.finditer(line):
                self.error(path, i, "%s: a commit hash as evidence (give the command instead)" % m.group(0))
            if line.lstrip().startswith("```"):
                fenced = not fenced
            if not fenced:
                for m in LINK.finditer(line):
                    self.check_link(path, here, i, m.group(1))
            self.check_path_line(path, i, line)
            for m in BACKTICK.finditer(line):
                for word in m.group(1).split():
                    self.check_repo_path(path, i, word)

    def check_link(self, path, here, lineno, target):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
            return
        file_part, _, anchor = target.partition("#")
        dest = path if file_part == "" else os.path.normpath(os.path.join(here, file_part))
        if not os.path.exists(dest):
            self.error(path, lineno, "%s: no such file" % target)
            return
        if anchor:
            if not dest.endswith(".md") or os.path.isdir(dest):
                self.error(path, lineno, "%s: an anchor into a file that is not markdown" % target)
            elif anchor not in self.heading_set(dest)[1]:
                self.error(path, lineno, "%s: no heading with the anchor #%s in %s" % (target, anchor, os.path.relpath(dest, self.root)))

    def check_repo_path(self, path, lineno, word):
        word = word.strip(".,;:()[]\"'")
        if not word.startswith(REPO_DIRS) or re.search(r"[<>*{}$|]|\.\.\.|[A-Z]{2,}", word):
            return
        word = re.sub(r":\d+$", "", word)
        if not os.path.exists(os.path.join(self.root, word)):
            self.error(path, lineno, "`%s`: no such file or directory in the repository" % word)

    def check_source(self, path):
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.read().split("\n")
        for i, line in enumerate(lines, 1):
            for rx, what in NARRATION:
                if rx.search(line) and "issue" not in what:
                    self.error(path, i, what)
            if re.search(r"(?<!docs/)\bDESIGN\.md\b", line):
                self.error(path, i, "cites DESIGN.md, which is not in the repository (docs/design.md is)")
            self.check_path_line(path, i, line)
            for m in HEADING_CITE.finditer(line):
                doc = "README.md" if m.group(1).startswith("README") else m.group(1)
                title = m.group(2) or m.group(3)
                target = os.path.join(self.root, doc)
                if not os.path.isfile(target):
                    self.error(path, i, "%s: no such file" % doc)
                elif norm_title(title) not in [norm_title(t) for t in self.heading_set(target)[0]]:
                    self.error(path, i, "%s has no heading \"%s\"" % (doc, title))
            for m in DOC_CITE.finditer(line):
                if not os.path.isfile(os.path.join(self.root, m.group(1))):
                    self.error(path, i, "%s: no such file" % m.group(1))

    def run(self):
        docs = doc_files(self.root)
        if not docs:
            self.error(os.path.join(self.root, "README.md"), 0, "no README.md")
        for p in docs:
            self.check_doc(p)
        for p in source_files(self.root):
            self.check_source(p)
        return self.errors


def self_test():
    """The checker on a small repository: a clean one passes, and each kind of break is caught."""
    ok = True

    def write(root, rel, text):
        p = os.path.join(root, rel)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "w", encoding="utf-8") as f:
            f.write(text)

    def fixture(root):
        write(root, "README.md", "# Tool\n\nSee [the method](docs/method.md#the-time-step) and "
                                 "[outputs](docs/method.md#outputs-run-and-foam_run).\n"
                                 "![surface](docs/figures/a.png)\n[up](#tool)\n`mps/solver.cpp:2` `scripts/run FILE`\n")
        write(root, "docs/method.md", "# Method\n\n## The time step\n\n## Outputs (`run` and `foam_run`)\n\n"
                                      "```\n# not a heading\n```\n[back](../README.md) [step](#the-time-step)\n")
        write(root, "docs/figures/a.png", "")
        write(root, "mps/solver.cpp", "// the step (docs/method.md, \"The time step\"; README \"Tool\")\nint x;\n")
        write(root, "scripts/run", "#!/bin/sh\n# mps/solver.cpp:1\n")

    breaks = [
        ("docs/method.md", "[x](missing.md)\n", "no such file"),
        ("docs/method.md", "[x](../README.md#nowhere)\n", "no heading with the anchor"),
        ("docs/method.md", "[x](#not-here)\n", "no heading with the anchor"),
        ("docs/method.md", "`mps/solver.cpp:9`\n", "the file has 2 lines"),
        ("docs/method.md", "`mps/gone.hpp` is cited\n", "no such file or directory"),
        ("docs/method.md", "measured in session 12\n", "session N"),
        ("docs/method.md", "as of commit 38059a1\n", "commit hash"),
        ("docs/method.md", "Design: `../shared/DESIGN.md`\n", "../shared"),
        ("docs/method.md", "done in issue 3\n", "issue N"),
        ("README.md", "line\n" * 200, "at most 200"),
        ("mps/solver.cpp", "// see README, \"Status\"\n", "no heading \"Status\""),
        ("mps/solver.cpp", "// see docs/vof.md, 'Mesh'\n", "docs/vof.md: no such file"),
        ("mps/solver.cpp", "// the contract (DESIGN.md)\n", "cites DESIGN.md"),
        ("scripts/run", "# mps/solver.cpp:40\n", "the file has 2 lines"),
        ("scripts/run", "# from session 16\n", "session N"),
    ]
    with tempfile.TemporaryDirectory() as root:
        fixture(root)
        errs = Checker(root).run()
        if errs:
            print("self-test: the clean fixture fails:\n  " + "\n  ".join(errs))
            ok = False
        for rel, extra, expect in breaks:
            with open(os.path.join(root, rel), encoding="utf-8") as f:
                before = f.read()
            with open(os.path.join(root, rel), "a", encoding="utf-8") as f:
                f.write(extra)
            errs = Checker(root).run()
            if not any(expect in e for e in errs):
                print("self-test: %s + %r not caught (expected %r), got %s" % (rel, extra[:40], expect, errs))
                ok = False
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(before)
    print("self-test: %s (%d breaks)" % ("ok" if ok else "FAILED", len(breaks)))
    return ok


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return 0 if self_test() else 1
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print("usage: check_links.py SOURCE_DIR | --self-test", file=sys.stderr)
        return 1
    if not self_test():  # the checker must catch each kind of break before its verdict counts
        return 1
    errors = Checker(argv[1]).run()
    for e in errors:
        print(e)
    print("check_links: %d problem(s) in README.md, docs/ and the sources" % len(errors))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
