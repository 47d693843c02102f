#!/usr/bin/env python3
"""Turns rota_bench's JSON (and the compile-cost JSON) into a table and a bar chart.

Benchmarks are named "<operation>/<scalar>/<count>/<variant>". Within each group (everything but
the variant) every variant's time per operation is compared with the "glm" and "eigen" variants of
the same group, from the same run: ratio = their time / this time (> 1 means faster than them).
With repetitions, the median is used.
"""
import argparse
import json
import math
import sys
from collections import OrderedDict


def load_benchmarks(path):
    with open(path) as f:
        data = json.load(f)
    rows = OrderedDict()
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        if name.endswith("/real_time"):
            name = name[: -len("/real_time")]
        parts = name.split("/")
        if len(parts) != 4:
            continue
        if b.get("items_per_second"):
            ns = 1e9 / b["items_per_second"]
        else:
            ns = None
        rows[name] = {
            "group": "/".join(parts[:3]),
            "variant": parts[3],
            "ns": ns,
            "bytes_per_second": b.get("bytes_per_second"),
            "max_err": b.get("max_err"),
            "mean_err": b.get("mean_err"),
        }
    return data.get("context", {}), rows


def fmt_ratio(base, ns):
    if base is None or ns is None:
        return ""
    return f"{base / ns:.1f}x"


def fmt_err(e):
    return "" if e is None else f"{e:.1e}"


def markdown(context, rows, compile_cost):
    out = []
    out.append("# rota benchmarks\n")
    out.append(f"Machine: {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz; "
               f"run {context.get('date', '')}.\n")
    out.append("Ratios are times of GLM (or Eigen) divided by the variant's time, measured in this one run on the "
               "same inputs; > 1 means faster. Errors are measured on the same inputs (see bench/README.md for "
               "what each error is).\n")
    groups = OrderedDict()
    for name, r in rows.items():
        groups.setdefault(r["group"], []).append(r)
    for group, members in groups.items():
        by_variant = {m["variant"]: m for m in members}
        glm = by_variant.get("glm", {}).get("ns")
        eigen = by_variant.get("eigen", {}).get("ns")
        out.append(f"\n## {group}\n")
        if group.startswith("memory/"):
            out.append("| variant | GB/s (read + write) |\n|---|---|")
            for m in members:
                bps = m.get("bytes_per_second")
                out.append(f"| {m['variant']} | {bps / 1e9:.1f} |" if bps else f"| {m['variant']} | |")
            continue
        out.append("| variant | ns / op | vs GLM | vs Eigen | max error | mean error |\n|---|---:|---:|---:|---:|---:|")
        for m in members:
            ns = m["ns"]
            out.append(f"| {m['variant']} | {ns:.2f} | {fmt_ratio(glm, ns)} | {fmt_ratio(eigen, ns)} | "
                       f"{fmt_err(m['max_err'])} | {fmt_err(m['mean_err'])} |" if ns else f"| {m['variant']} | | | | | |")
    if compile_cost:
        out.append("\n## Compile cost of the include\n")
        out.append(f"`{compile_cost['command']}`, median of {compile_cost['runs']} runs each.\n")
        out.append("| translation unit | seconds | preprocessed lines |\n|---|---:|---:|")
        for tu in compile_cost["units"]:
            out.append(f"| {tu['name']} | {tu['seconds']:.3f} | {tu['lines']} |")
    return "\n".join(out) + "\n"


def svg_chart(rows, path):
    """Horizontal bars: each variant's speed relative to GLM in its group (log scale)."""
    bars = []
    groups = OrderedDict()
    for name, r in rows.items():
        groups.setdefault(r["group"], []).append(r)
    for group, members in groups.items():
        glm = {m["variant"]: m for m in members}.get("glm", {}).get("ns")
        if not glm:
            continue
        for m in members:
            if m["ns"]:
                bars.append((f"{group} {m['variant']}", glm / m["ns"], m["variant"]))
    if not bars:
        return
    width, left, bar_h, gap = 900, 330, 16, 4
    top = 40
    height = top + len(bars) * (bar_h + gap) + 40
    max_ratio = max(r for _, r, _ in bars)
    lo, hi = math.log10(0.1), math.log10(max(10.0, max_ratio * 1.2))

    def x(r):
        return left + (math.log10(max(r, 0.1)) - lo) / (hi - lo) * (width - left - 20)

    colours = {"glm": "#999999", "eigen": "#bbbbbb"}
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" '
             f'font-size="11">',
             f'<text x="10" y="20" font-size="14">Speed relative to GLM in the same run (log scale; 1 = GLM)</text>']
    for decade in range(int(math.floor(lo)), int(math.ceil(hi)) + 1):
        for mult in (1, 2, 5):
            r = mult * 10 ** decade
            if lo <= math.log10(r) <= hi:
                parts.append(f'<line x1="{x(r):.1f}" y1="{top - 5}" x2="{x(r):.1f}" y2="{height - 30}" '
                             f'stroke="#e0e0e0"/>')
                parts.append(f'<text x="{x(r):.1f}" y="{height - 15}" text-anchor="middle">{r:g}x</text>')
    for i, (label, ratio, variant) in enumerate(bars):
        y = top + i * (bar_h + gap)
        colour = colours.get(variant, "#3b78c2")
        parts.append(f'<text x="{left - 6}" y="{y + bar_h - 4}" text-anchor="end">{label}</text>')
        parts.append(f'<rect x="{x(0.1):.1f}" y="{y}" width="{max(1.0, x(ratio) - x(0.1)):.1f}" height="{bar_h}" '
                     f'fill="{colour}"/>')
        parts.append(f'<text x="{x(ratio) + 4:.1f}" y="{y + bar_h - 4}">{ratio:.1f}x</text>')
    parts.append(f'<line x1="{x(1):.1f}" y1="{top - 5}" x2="{x(1):.1f}" y2="{height - 30}" stroke="#333"/>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("bench_json")
    parser.add_argument("--compile-cost", help="JSON written by scripts/compile_cost.py")
    parser.add_argument("--markdown", help="write the table here")
    parser.add_argument("--svg", help="write the bar chart here")
    args = parser.parse_args()
    context, rows = load_benchmarks(args.bench_json)
    compile_cost = None
    if args.compile_cost:
        with open(args.compile_cost) as f:
            compile_cost = json.load(f)
    text = markdown(context, rows, compile_cost)
    sys.stdout.write(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    if args.svg:
        svg_chart(rows, args.svg)


if __name__ == "__main__":
    main()
