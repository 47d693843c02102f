#!/usr/bin/env python3
"""scripts/bench_batch_report.py JSON...: the tables of scripts/bench-batch.

Each JSON is one Google Benchmark run of bench/rota_bench (one build). For every operation, scalar
type and size it prints rota's batch time per element against the GLM and Eigen loops of the same
run (ratio = their time / rota's), and for the out-of-cache rows the time over the memcpy bound of
the same run (the bytes the operation reads and writes at the memcpy rate). Then the targets of
batch.hpp's speed issue, each with its measured ratio.
"""
import json
import sys


def load(path):
    with open(path) as f:
        doc = json.load(f)
    rows = {}
    for b in doc["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b["run_name"] if "run_name" in b else b["name"]
        parts = name.split("/")
        ns = b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        rows[name] = {"parts": parts, "ns": ns, "bytes": b.get("bytes_per_second"), "items": b.get("items_per_second")}
    return doc.get("context", {}), rows


def per_element(row, n):
    # items_per_second is per element for every benchmark of the suite
    if row["items"]:
        return 1e9 / row["items"]
    return row["ns"] / n


def main(paths):
    targets = []
    for path in paths:
        context, rows = load(path)
        label = path.split("bench_batch_")[-1].removesuffix(".json")
        level = context.get("rota_batch_level", "?")
        copy = rows.get("memory/copy/268435456/memcpy")
        bandwidth = copy["bytes"] if copy else None
        print(f"\n## {label}: batch level {level}" + (f", memcpy {bandwidth / 1e9:.1f} GB/s" if bandwidth else ""))
        print("| op | type | n | rota batch ns | GLM ns | Eigen ns (deform_mesh: rota scalar loop) | vs GLM | vs Eigen (scalar) | / memcpy bound |")
        print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
        for name, row in sorted(rows.items()):
            p = row["parts"]
            if len(p) != 4 or p[3] != "rota_batch":
                continue
            op, scalar, n = p[0], p[1], int(p[2])
            base = f"{op}/{scalar}/{n}/"
            mine = per_element(row, n)
            glm = rows.get(base + "glm")
            eigen = rows.get(base + "eigen") or rows.get(base + "rota_scalar")
            g = per_element(glm, n) if glm else None
            e = per_element(eigen, n) if eigen else None
            bound = ""
            if bandwidth and row["bytes"] and n > 100000:
                # time over the time memcpy needs for the same bytes
                bound = f"{bandwidth / row['bytes']:.2f}x"
            cells = [op, scalar, str(n), f"{mine:.2f}", f"{g:.2f}" if g else "", f"{e:.2f}" if e else "",
                     f"{g / mine:.1f}x" if g else "", f"{e / mine:.1f}x" if e else "", bound]
            print("| " + " | ".join(cells) + " |")
            if n == 1024 and scalar == "float":
                if op == "slerp" and g:
                    targets.append((label, "batch slerp vs glm::slerp", g / mine))
                if op.startswith("polar_") and e:
                    targets.append((label, f"batch polar vs Eigen ({op})", e / mine))
                if op in ("rotate", "transform_points") and g:
                    targets.append((label, f"batch::{op} vs GLM loop", g / mine))
            if bound:
                targets.append((label, f"{op} {scalar} {n}: time / memcpy bound", bandwidth / row["bytes"]))
    print("\n## Ratios for the targets")
    for label, what, value in targets:
        print(f"- {label}: {what}: {value:.2f}x")


if __name__ == "__main__":
    main(sys.argv[1:])
