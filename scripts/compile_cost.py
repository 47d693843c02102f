#!/usr/bin/env python3
"""Times the compilation of an otherwise empty translation unit that includes rota, against the
GLM include set that covers the same ground, with the same compiler and flags. Writes JSON."""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

UNITS = [
    ("rota: #include <rota/rota.hpp>", "#include <rota/rota.hpp>\n"),
    ("glm: glm.hpp + gtc/quaternion.hpp + gtc/matrix_transform.hpp",
     "#include <glm/glm.hpp>\n#include <glm/gtc/quaternion.hpp>\n#include <glm/gtc/matrix_transform.hpp>\n"),
    ("baseline: empty translation unit", "\n"),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--cxx", default=os.environ.get("CXX", "g++"))
    parser.add_argument("--flags", default="-std=c++17 -O2 -march=x86-64-v3")
    parser.add_argument("--include", default="include")
    parser.add_argument("--runs", type=int, default=15)
    parser.add_argument("--output", required=True)
    args = parser.parse_args()
    flags = args.flags.split() + ["-I", os.path.abspath(args.include)]
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        sources = []
        for i, (name, text) in enumerate(UNITS):
            path = os.path.join(tmp, f"unit{i}.cpp")
            with open(path, "w") as f:
                f.write(text)
            sources.append((name, path))
        times = {name: [] for name, _ in sources}
        for _ in range(args.runs):  # interleaved, so machine noise hits every unit alike
            for name, path in sources:
                start = time.perf_counter()
                subprocess.run([args.cxx, *flags, "-c", path, "-o", os.devnull], check=True)
                times[name].append(time.perf_counter() - start)
        for name, path in sources:
            pre = subprocess.run([args.cxx, *flags, "-E", path], check=True, capture_output=True, text=True)
            results.append({"name": name, "seconds": statistics.median(times[name]),
                            "lines": pre.stdout.count("\n")})
    report = {"command": " ".join([args.cxx, args.flags, "-c <unit>.cpp"]), "runs": args.runs, "units": results}
    with open(args.output, "w") as f:
        json.dump(report, f, indent=2)
    for r in results:
        print(f"compile cost: {r['seconds']:.3f} s  {r['lines']:7d} lines  {r['name']}", file=sys.stderr)


if __name__ == "__main__":
    main()
