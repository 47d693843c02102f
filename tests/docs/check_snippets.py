#!/usr/bin/env python3
"""Every ```cpp block of README.md and docs/*.md compiles (ctest docs.snippets).

Each block becomes one translation unit, checked with `<compiler> -std=c++17 -fsyntax-only` and the
project's warning flags as errors (cmake/warnings.cmake), less the unused-variable warnings (a
snippet shows values it does not use). GLM, Eigen and OpenMesh are on the include path. `#line`
directives point the compiler's messages at the Markdown file's lines.

How a block is compiled is said by an HTML comment (invisible on the rendered page) on the line or
lines just before its fence:

  (none)                    a block with `int main(` is a whole file; any other block is a body:
                            its #include lines go to file scope (plus <rota/rota.hpp> when none names
                            a rota header),
                            the rest into a function body.
  <!-- snippet: body -->    a body, said explicitly;
  <!-- snippet: file -->    a whole translation unit as written (definitions at file scope);
  <!-- snippet: fragment --> not compiled: pseudo-code that cannot compile alone. Keep these rare.

After `body` or `file`, more lines up to `-->` are setup code, placed before the block (in the
function for a body, at file scope for a file): the declarations of the names a snippet uses
without defining, e.g.

  <!-- snippet: body
  #include <rota/polar.hpp>
  const rota::mat3d m = rota::mat3d::identity();
  -->

Usage: check_snippets.py --cxx g++ --out DIR [--isystem DIR]... [--jobs N] [--list]
"""
import argparse
import concurrent.futures
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
WARNINGS = ["-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow", "-Wdouble-promotion", "-Werror",
            "-Wno-unused-variable", "-Wno-unused-but-set-variable", "-Wno-unused-parameter",
            "-Wno-unused-local-typedefs"]
MARKER = re.compile(r"<!--\s*snippet:\s*(\w+)(.*?)-->", re.S)


class Block:
    def __init__(self, page, line, code, mode, setup, setup_line):
        self.page, self.line, self.code, self.mode = page, line, code, mode
        self.setup, self.setup_line = setup, setup_line

    @property
    def name(self):
        return f"{self.page}:{self.line}"


def blocks(page):
    lines = open(os.path.join(ROOT, page), encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        m = re.match(r"^\s*```+\s*(\S*)", lines[i])
        if not m:
            i += 1
            continue
        j = i + 1
        while j < len(lines) and not re.match(r"^\s*```+\s*$", lines[j]):
            j += 1
        if m.group(1) in ("cpp", "c++", "cxx"):
            # A marker: the comment that ends on the last non-blank line before the fence.
            k = i - 1
            while k >= 0 and not lines[k].strip():
                k -= 1
            mode, setup, setup_line = None, "", 0
            if k >= 0 and lines[k].rstrip().endswith("-->"):
                start = k
                while start > 0 and "<!--" not in lines[start]:
                    start -= 1
                marker = MARKER.search("\n".join(lines[start:k + 1]))
                if marker:
                    mode = marker.group(1)
                    if mode not in ("body", "file", "fragment"):
                        raise SystemExit(f"{page}:{start + 1}: unknown snippet mode {mode!r} (body, file, fragment)")
                    rest = marker.group(2)
                    setup = rest.split("\n", 1)[1] if "\n" in rest else ""
                    setup_line = start + 2
            code = "\n".join(lines[i + 1:j])
            if mode is None:
                mode = "file" if re.search(r"\bint\s+main\s*\(", code) else "body"
            yield Block(page, i + 2, code, mode, setup, setup_line)
        i = j + 1


def translation_unit(b):
    def located(text, line):
        return f'#line {line} "{b.page}"\n{text}\n'

    if b.mode == "file":
        return (located(b.setup, b.setup_line) if b.setup.strip() else "") + located(b.code, b.line)
    # A body: #include lines (of the setup and the block) at file scope, the rest in a function.
    head, setup, body = [], [], []
    for text, first, out in ((b.setup, b.setup_line, setup), (b.code, b.line, body)):
        for n, line in enumerate(text.split("\n")):
            if re.match(r"^\s*#\s*include\b", line):
                head.append(f'#line {first + n} "{b.page}"\n{line}')
                out.append("")  # keeps the line numbers
            else:
                out.append(line)
    if not any("<rota/" in h for h in head):
        head.append("#include <rota/rota.hpp>")
    tu = "\n".join(head) + "\n\nvoid rota_snippet();\nvoid rota_snippet() {\n"
    if b.setup.strip():
        tu += located("\n".join(setup), b.setup_line)
    return tu + located("\n".join(body), b.line) + "}\n"


def compile_block(index, b, args):
    path = os.path.join(args.out, f"snippet_{index:02d}.cpp")
    with open(path, "w", encoding="utf-8") as f:
        f.write(translation_unit(b))
    flags = ["-std=c++17", "-fsyntax-only", "-I", os.path.join(ROOT, "include")]
    for d in args.isystem:
        flags += ["-isystem", d]
    if "__global__" in b.code:  # a CUDA kernel, checked as host C++: the built-ins declared
        flags += ["-D__global__=", "-include", os.path.join(ROOT, "tests", "docs", "cuda_shim.hpp")]
    r = subprocess.run([args.cxx] + flags + WARNINGS + [path], capture_output=True, text=True, cwd=ROOT)
    return b, path, r.returncode, r.stdout + r.stderr


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cxx", default=os.environ.get("CXX", "g++"))
    p.add_argument("--out", default=None)
    p.add_argument("--isystem", action="append", default=[])
    p.add_argument("--jobs", type=int, default=int(os.environ.get("ROTA_SNIPPET_JOBS", "2")))
    p.add_argument("--list", action="store_true", help="list the blocks and their modes, compile nothing")
    p.add_argument("pages", nargs="*")
    args = p.parse_args()
    system = {"/usr/include", "/usr/local/include"}  # repeating them breaks #include_next
    args.isystem = [d for item in args.isystem for d in item.split(";") if d and os.path.normpath(d) not in system]
    pages = args.pages or ["README.md"] + sorted(
        "docs/" + f for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
    found = [b for page in pages for b in blocks(page)]
    if args.list:
        for b in found:
            print(f"{b.name}: {b.mode}")
        return 0
    args.out = args.out or os.path.join(ROOT, "build", "snippets")
    os.makedirs(args.out, exist_ok=True)
    todo = [(i, b) for i, b in enumerate(found) if b.mode != "fragment"]
    if not todo:  # the docs have compilable blocks: none found means the extraction broke
        print("docs.snippets: no ```cpp block to compile was found in " + ", ".join(pages))
        return 1
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for b, path, rc, output in pool.map(lambda ib: compile_block(ib[0], ib[1], args), todo):
            if rc != 0:
                failed += 1
                print(f"FAILED {b.name} ({b.mode}, {path}):\n{output}")
    skipped = len(found) - len(todo)
    print(f"docs.snippets: {len(found)} cpp blocks, {len(todo)} compiled with {args.cxx}, "
          f"{skipped} marked fragment, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
