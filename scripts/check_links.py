#!/usr/bin/env python3
"""Check the relative links and images of every tracked Markdown file.

For each *.md file that git tracks (outside node_modules and tests/gltf/validator), every
relative link target and image path must exist (file or folder), and every #anchor into a
Markdown file must match one of its headings, by GitHub's rules: the heading's text in lower
case, punctuation other than - and _ removed, spaces turned into -, a repeated heading getting
-1, -2, ... Links with a scheme (http:, https:, mailto:, ...) are not checked; neither is
anything inside code (fenced blocks and `code spans`).

Usage: python3 scripts/check_links.py [REPO_ROOT]   (default: the repository holding this script)
Exit status 0 when every link resolves, 1 otherwise, with one line per broken link:
    file:line: target (reason)
Standard library only.
"""

import os
import re
import subprocess
import sys
import unicodedata
from urllib.parse import unquote

SKIPPED_PREFIXES = ("tests/gltf/validator/",)
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
ATX_HEADING = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$")
SETEXT_UNDERLINE = re.compile(r"^ {0,3}(=+|-+)[ \t]*$")
REFERENCE_DEFINITION = re.compile(r"^ {0,3}\[[^\]]+\]:[ \t]*(<[^>]*>|\S+)", re.MULTILINE)
HTML_ATTRIBUTE = re.compile(r"<(?:a|img|source)\b[^>]*?\b(?:href|src)\s*=\s*(\"[^\"]*\"|'[^']*')", re.IGNORECASE)
HTML_ANCHOR = re.compile(r"<[a-z]+\b[^>]*?\b(?:id|name)\s*=\s*(\"[^\"]*\"|'[^']*')", re.IGNORECASE)


def tracked_markdown(root):
    """The Markdown files git tracks (a walk of the tree when there is no git checkout)."""
    try:
        out = subprocess.run(["git", "ls-files", "-z", "*.md"], cwd=root, check=True,
                             capture_output=True).stdout.decode("utf-8")
        files = [f for f in out.split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for folder, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if not d.startswith(".") and not d.startswith("build")]
            for name in names:
                if name.endswith(".md"):
                    files.append(os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/"))
    return sorted(f for f in files
                  if "node_modules" not in f.split("/") and not f.startswith(SKIPPED_PREFIXES))


def blank(text, start, end):
    """text with [start, end) replaced by spaces, newlines kept (so line numbers stay)."""
    return text[:start] + re.sub(r"[^\n]", " ", text[start:end]) + text[end:]


def strip_code(text):
    """Blanks fenced code blocks and code spans, keeping every line where it was."""
    lines = text.split("\n")
    fence = None
    for i, line in enumerate(lines):
        m = FENCE.match(line)
        if fence is None and m:
            fence = m.group(1)
            lines[i] = ""
        elif fence is not None:
            if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence) and \
                    line.strip() == m.group(1):
                fence = None
            lines[i] = ""
    text = "\n".join(lines)
    # Code spans: a run of n backticks up to the next run of exactly n, within one paragraph.
    pos = 0
    while True:
        m = re.compile(r"`+").search(text, pos)
        if not m:
            break
        ticks = m.group(0)
        closer = re.compile(r"(?<!`)" + ticks + r"(?!`)")
        paragraph_end = text.find("\n\n", m.end())
        if paragraph_end < 0:
            paragraph_end = len(text)
        c = closer.search(text, m.end(), paragraph_end)
        if not c:
            pos = m.end()
            continue
        text = blank(text, m.start(), c.end())
        pos = c.end()
    return text


def heading_text(raw):
    """The text GitHub renders for a heading's Markdown (what its slug is made from)."""
    text = re.sub(r"!\[([^\]]*)\]\([^)]*\)", "", raw)          # images: no text
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)       # links: their text
    text = re.sub(r"\[([^\]]*)\]\[[^\]]*\]", r"\1", text)      # reference links
    text = re.sub(r"<[^>]+>", "", text)                       # HTML tags
    text = re.sub(r"\\(.)", r"\1", text)                      # backslash escapes
    text = text.replace("`", "").replace("*", "")
    text = re.sub(r"(?<![A-Za-z0-9])_+|_+(?![A-Za-z0-9])", "", text)  # _emphasis_, not snake_case
    return text.strip()


def slug(text):
    """GitHub's slug of a heading text (github-slugger): lower case, only letters, digits,
    marks, '-', '_' and spaces kept, spaces turned into '-'."""
    kept = []
    for c in text.lower():
        if c in "-_ " or unicodedata.category(c)[0] in "LNM":
            kept.append(c)
    return "".join(kept).replace(" ", "-")


def anchors_of(path, cache):
    """Every anchor of a Markdown file: its headings' slugs (with -1, -2 for repeats) and any
    explicit HTML id or name."""
    if path in cache:
        return cache[path]
    with open(path, encoding="utf-8") as f:
        text = f.read()
    # Headings are found in the text without code (a "# x" line in a fenced block is none), and
    # their text is taken from the raw line (code spans count in the slug).
    lines = strip_code(text).split("\n")
    raw_lines = text.split("\n")
    headings = []
    for i, line in enumerate(lines):
        if ATX_HEADING.match(line) and line.strip():
            m = ATX_HEADING.match(raw_lines[i])
            headings.append((m.group(2) or "") if m else "")
        elif i > 0 and SETEXT_UNDERLINE.match(raw_lines[i]) and line == raw_lines[i] and \
                lines[i - 1].strip() and not ATX_HEADING.match(lines[i - 1]) and \
                not lines[i - 1].lstrip().startswith(("-", "*", "+", "|", ">")):
            # A setext heading: a line of = or - (not in code) under a paragraph line.
            headings.append(raw_lines[i - 1].strip())
    occurrences = {}
    found = set()
    for h in headings:
        base = slug(heading_text(h))
        result = base
        while result in occurrences:
            occurrences[base] += 1
            result = "%s-%d" % (base, occurrences[base])
        occurrences[result] = 0
        found.add(result)
    for m in HTML_ANCHOR.finditer(strip_code(text)):
        found.add(m.group(1)[1:-1])
    cache[path] = found
    return found


def link_targets(text):
    """(offset, target) of every inline link or image, reference definition and HTML href/src."""
    targets = []
    pos = 0
    while True:
        i = text.find("](", pos)
        if i < 0:
            break
        j = i + 2
        while j < len(text) and text[j] in " \t":
            j += 1
        if j < len(text) and text[j] == "<":
            end = text.find(">", j)
            if end < 0:
                pos = i + 2
                continue
            target = text[j + 1:end]
        else:
            depth, k = 0, j
            while k < len(text) and not text[k].isspace():
                if text[k] == "\\":
                    k += 2
                    continue
                if text[k] == "(":
                    depth += 1
                elif text[k] == ")":
                    if depth == 0:
                        break
                    depth -= 1
                k += 1
            target = text[j:k]
        if target:
            targets.append((i, target))
        pos = i + 2
    for m in REFERENCE_DEFINITION.finditer(text):
        t = m.group(1)
        targets.append((m.start(1), t[1:-1] if t.startswith("<") else t))
    for m in HTML_ATTRIBUTE.finditer(text):
        targets.append((m.start(1), m.group(1)[1:-1]))
    return sorted(targets)


def check(root):
    broken = []
    checked = 0
    cache = {}
    files = tracked_markdown(root)
    for name in files:
        path = os.path.join(root, name)
        if not os.path.isfile(path):
            continue  # tracked but deleted in the work tree
        with open(path, encoding="utf-8") as f:
            text = f.read()
        code_free = strip_code(text)
        for offset, target in link_targets(code_free):
            line = code_free.count("\n", 0, offset) + 1
            if SCHEME.match(target) or target.startswith("//"):
                continue  # http(s):, mailto: and other schemes: not checked
            checked += 1
            where, _, anchor = target.partition("#")
            where = unquote(where)
            anchor = unquote(anchor)
            if where:
                if where.startswith("/"):
                    resolved = os.path.normpath(os.path.join(root, where.lstrip("/")))
                else:
                    resolved = os.path.normpath(os.path.join(os.path.dirname(path), where))
                if not os.path.exists(resolved):
                    broken.append("%s:%d: %s (no such file or folder)" % (name, line, target))
                    continue
            else:
                resolved = path
            if anchor and resolved.endswith(".md") and os.path.isfile(resolved):
                if anchor not in anchors_of(resolved, cache):
                    shown = os.path.relpath(resolved, root).replace(os.sep, "/")
                    broken.append("%s:%d: %s (no heading '%s' in %s)" % (name, line, target, anchor, shown))
    return files, checked, broken


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    try:
        root = subprocess.run(["git", "rev-parse", "--show-toplevel"], cwd=root, check=True,
                              capture_output=True).stdout.decode("utf-8").strip() or root
    except (OSError, subprocess.CalledProcessError):
        pass
    files, checked, broken = check(root)
    for line in broken:
        print(line)
    if broken:
        print("%d of %d links in %d Markdown files are broken" % (len(broken), checked, len(files)))
        return 1
    print("%d links in %d Markdown files checked: all resolve" % (checked, len(files)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
