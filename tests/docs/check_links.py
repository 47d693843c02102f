#!/usr/bin/env python3
"""The repository refers only to files it has (ctest docs.links).

1. Every relative link in README.md and docs/*.md -- [text](target), [label]: target, <img src="...">
   -- names a file or folder of the repository, and a #anchor into a Markdown file names one of its
   headings (GitHub's anchors: lower case, punctuation dropped, spaces to hyphens), and every header
   they name (`<rota/view/camera.hpp>`, `rota/core/vec.hpp`) is in include/, and every repository
   path they quote (`tests/rotation/test_matrix.cpp`, `scripts/demo`) exists.
2. README.md names every macro that include/rota/config.hpp defines (its "Configuration macros").
3. No tracked file (git ls-files; the working tree's contents) mentions files that are not in the
   repository: the private design notes and formula sheet and the lecture's reference folder that
   earlier comments cited. CHANGELOG.md (which records their removal) and this script are not searched.

Usage: check_links.py [source_dir]. Exit status 1 with one line per problem.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
SELF = os.path.relpath(os.path.abspath(__file__), ROOT)
# Spelled in pieces so that this file does not match itself when copied elsewhere.
FORBIDDEN = ["DESIGN" + ".md", "geometry" + "-formulas", "refs" + "/"]
NOT_SEARCHED = {SELF, "CHANGELOG.md"}

INLINE = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFDEF = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
HTML = re.compile(r"""<(?:img|a|source)\b[^>]*?\b(?:src|href|srcset)\s*=\s*["']([^"']+)["']""", re.I)


def slug(heading):
    text = re.sub(r"`|\*\*|__", "", heading.strip()).lower()
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link in a heading: its text
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def headings(path, cache={}):
    if path not in cache:
        anchors, seen, fence = set(), {}, False
        for line in open(path, encoding="utf-8"):
            if re.match(r"^\s*(```|~~~)", line):
                fence = not fence
            m = None if fence else re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                s = slug(m.group(1))
                n = seen.get(s, 0)
                seen[s] = n + 1
                anchors.add(s if n == 0 else f"{s}-{n}")
        anchors.update(re.findall(r"""<a\s+(?:name|id)\s*=\s*["']([^"']+)["']""", open(path, encoding="utf-8").read()))
        cache[path] = anchors
    return cache[path]


def links(path):
    fence = False
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if re.match(r"^\s*(```|~~~)", line):
            fence = not fence
            continue
        if fence:
            continue
        code_free = re.sub(r"`[^`]*`", "", line)
        for regex in (INLINE, HTML):
            for target in regex.findall(code_free):
                yield number, target
        m = REFDEF.match(code_free)
        if m:
            yield number, m.group(1)


def check_links(problems):
    pages = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
    count = 0
    for page in pages:
        source = os.path.join(ROOT, page)
        for number, target in links(source):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I):  # https:, mailto:, ...
                continue
            count += 1
            file_part, _, anchor = target.partition("#")
            resolved = source if not file_part else os.path.normpath(os.path.join(os.path.dirname(source), file_part))
            where = f"{page}:{number}: link {target!r}"
            if not os.path.exists(resolved):
                problems.append(f"{where}: no file {os.path.relpath(resolved, ROOT)}")
            elif not resolved.startswith(ROOT + os.sep) and resolved != ROOT:
                problems.append(f"{where}: points outside the repository")
            elif anchor and resolved.endswith(".md") and anchor.lower() not in headings(resolved):
                problems.append(f"{where}: no heading #{anchor} in {os.path.relpath(resolved, ROOT)}")
    return count


def check_headers(problems):
    pages = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
    count = 0
    for page in pages:
        for number, line in enumerate(open(os.path.join(ROOT, page), encoding="utf-8"), 1):
            for header in re.findall(r"(?<![\w.-])rota/[\w/]+\.hpp", line):
                count += 1
                if not os.path.isfile(os.path.join(ROOT, "include", header)):
                    problems.append(f"{page}:{number}: names the header {header}, which is not in include/")
    return count


PATH_IN_CODE = re.compile(r"`((?:tests|include|docs|scripts|apps|examples|cmake|bench)/[\w./-]*\w)`")


def check_paths(problems):
    count = 0
    for page in ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md")):
        for number, line in enumerate(open(os.path.join(ROOT, page), encoding="utf-8"), 1):
            for path in PATH_IN_CODE.findall(line):
                if "*" in path or "<" in path:
                    continue
                count += 1
                if not os.path.exists(os.path.join(ROOT, path)):
                    problems.append(f"{page}:{number}: quotes the path {path}, which is not in the repository")
    return count


def check_macros(problems):
    config = open(os.path.join(ROOT, "include", "rota", "config.hpp"), encoding="utf-8").read()
    readme = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    macros = sorted(set(re.findall(r"^\s*#\s*define\s+(ROTA_\w+)", config, re.M)))
    for m in macros:
        if not re.search(r"\b" + m + r"\b", readme):
            problems.append(f"README.md: does not name {m}, which include/rota/config.hpp defines")
    return len(macros)


def tracked_files():
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files", "-z"], check=True, capture_output=True).stdout
        return [f for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):  # a source tree without git: every file but builds
        files = []
        for d, dirs, names in os.walk(ROOT):
            dirs[:] = [x for x in dirs if x not in (".git", "build", "out")]
            files += [os.path.relpath(os.path.join(d, n), ROOT) for n in names]
        return files


def check_mentions(problems):
    count = 0
    for rel in tracked_files():
        path = os.path.join(ROOT, rel)
        if rel in NOT_SEARCHED or not os.path.isfile(path):
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        count += 1
        for number, line in enumerate(text.split("\n"), 1):
            for word in FORBIDDEN:
                if word in line:
                    problems.append(f"{rel}:{number}: mentions {word}, which is not in the repository: {line.strip()}")
    return count


def main():
    problems = []
    n_links = check_links(problems)
    n_headers = check_headers(problems)
    n_paths = check_paths(problems)
    n_macros = check_macros(problems)
    n_files = check_mentions(problems)
    for p in problems:
        print(p)
    print(f"docs.links: {n_links} relative links, {n_headers} header names and {n_paths} quoted paths in README.md "
          f"and docs/*.md, {n_macros} config.hpp macros in README.md, "
          f"{n_files} tracked files searched "
          f"for {', '.join(FORBIDDEN)}: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
