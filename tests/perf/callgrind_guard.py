#!/usr/bin/env python3
"""The instruction-count guard of issue 19: runs tests/perf/callgrind_ops (every everyday operation
over 256 fixed elements, each in its own run_<operation>() function) under valgrind's callgrind,
takes each run_ function's inclusive instruction count and compares it with the count recorded in
callgrind_counts.json for this configuration (compiler, version, flags). Fails when an operation
grows by more than --tolerance (10 %) over its record; a count that drops by more than that is
reported (re-record to keep the guard tight). Exit code 77 (ctest: skipped) when valgrind is not
installed or nothing is recorded for this configuration.

  callgrind_guard.py --binary B --counts JSON --config KEY            check
  callgrind_guard.py --binary B --counts JSON --config KEY --record   (re)record this configuration
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77


def inclusive_counts(path):
    """Inclusive Ir per function of a callgrind output file: self cost plus the costs of its calls."""
    names = {}
    inclusive = {}
    current = None
    pending_call = False

    def name_of(spec):
        m = re.match(r"\((\d+)\)(?: (.*))?$", spec)
        if not m:
            return spec
        if m.group(2) is not None:
            names[m.group(1)] = m.group(2)
        return names.get(m.group(1), m.group(1))

    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("fn="):
                current = name_of(line[3:])
                inclusive.setdefault(current, 0)
                continue
            if line.startswith("cfn="):
                name_of(line[4:])
                continue
            if line.startswith("calls="):
                pending_call = True
                continue
            if line and (line[0].isdigit() or line[0] in "+-*"):
                parts = line.split()
                cost = int(parts[1]) if len(parts) > 1 else 0
                if current is not None:
                    inclusive[current] += cost  # self cost, or (after calls=) the call's inclusive cost
                pending_call = False
    return inclusive


def measure(binary):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out, os.path.abspath(binary)], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        counts = {}
        for name, cost in inclusive_counts(out).items():
            m = re.search(r"run_(\w+)\(\)", name)
            if m:
                counts[m.group(1)] = counts.get(m.group(1), 0) + cost
        return counts


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", required=True)
    ap.add_argument("--counts", required=True)
    ap.add_argument("--config", required=True)
    ap.add_argument("--tolerance", type=float, default=0.10)
    ap.add_argument("--record", action="store_true")
    args = ap.parse_args()

    recorded = {}
    if os.path.exists(args.counts):
        with open(args.counts) as f:
            recorded = json.load(f)
    if not args.record and args.config not in recorded:
        print(f"callgrind_guard: no counts recorded for '{args.config}' in {args.counts}: skipped "
              "(record them with --record)")
        return SKIP
    if shutil.which("valgrind") is None:
        print("callgrind_guard: valgrind is not installed: skipped")
        return SKIP

    counts = measure(args.binary)
    if not counts:
        print("callgrind_guard: no run_ functions found in the callgrind output")
        return 1
    if args.record:
        recorded[args.config] = dict(sorted(counts.items()))
        with open(args.counts, "w") as f:
            json.dump(recorded, f, indent=2, sort_keys=True)
            f.write("\n")
        for name, n in sorted(counts.items()):
            print(f"{name:18s} {n:10d}")
        print(f"callgrind_guard: recorded {len(counts)} operations for '{args.config}'")
        return 0

    failed = []
    print(f"{'operation':18s} {'recorded':>10s} {'now':>10s} {'change':>8s}")
    for name, old in sorted(recorded[args.config].items()):
        new = counts.get(name)
        if new is None:
            failed.append(f"{name}: missing from the run")
            continue
        change = new / old - 1
        flag = ""
        if change > args.tolerance:
            failed.append(f"{name}: {old} -> {new} instructions (+{100 * change:.1f} %)")
            flag = "  GREW"
        elif change < -args.tolerance:
            flag = "  dropped: re-record"
        print(f"{name:18s} {old:10d} {new:10d} {100 * change:+7.1f}%{flag}")
    if failed:
        print("callgrind_guard: operations grew by more than {:.0f} %:".format(100 * args.tolerance))
        for f in failed:
            print("  " + f)
        return 1
    print("callgrind_guard: every operation within {:.0f} % of its record".format(100 * args.tolerance))
    return 0


if __name__ == "__main__":
    sys.exit(main())
