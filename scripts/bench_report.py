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
            "norm_err": b.get("norm_err"),
            "orth_err": b.get("orth_err"),
            "back_err": b.get("back_err"),
            "dist_err": b.get("dist_err"),
        }
    return data.get("context", {}), rows


def fmt_ratio(base, ns):
    if base is None or ns is None:
        return ""
    return f"{base / ns:.1f}x"


def fmt_err(e):
    return "" if e is None else f"{e:.1e}"


ERROR_COLUMNS = {
    "slerp": [("max_err", "max angle error (rad)"), ("mean_err", "mean angle error (rad)"),
              ("norm_err", "max ||q| − 1|")],
    "polar": [("orth_err", "max ‖QᵀQ − I‖"), ("back_err", "max ‖M − QS‖/‖M‖"), ("dist_err", "max ‖Q − Q_ref‖")],
}

# The targets: (what, group, variant, baseline variant, minimum ratio, error key, maximum error);
# a maximum error of "baseline" means: no more than the baseline variant's own error in this run.
TARGETS = [
    ("batch slerp float in cache >= 15x glm::slerp, max err <= 3e-7 rad", "slerp/float/1024", "rota_batch", "glm", 15,
     "max_err", 3e-7),
    ("slerp float per call >= 2x GLM at <= its angle error", "slerp/float/1024", "rota", "glm", 2, "max_err",
     "baseline"),
    ("slerp float per call >= 2x Eigen at <= its angle error", "slerp/float/1024", "rota", "eigen", 2, "max_err",
     "baseline"),
    ("slerp double per call >= 1.5x GLM, err <= 1e-15", "slerp/double/1024", "rota", "glm", 1.5, "max_err", 1e-15),
    ("batch polar float >= 40x Eigen (random)", "polar_random/float/1024", "rota_batch", "eigen", 40, "orth_err", 1e-6),
    ("batch polar float >= 40x Eigen (kappa <= 1e3), orth <= 1e-6", "polar_stretch/float/1024", "rota_batch", "eigen",
     40, "orth_err", 1e-6),
    ("batch polar float >= 40x Eigen (near rotations)", "polar_near_rotation/float/1024", "rota_batch", "eigen", 40,
     "orth_err", 1e-6),
    ("polar double per call >= 5x Eigen (random), err <= 1e-12", "polar_random/double/1024", "rota", "eigen", 5,
     "back_err", 1e-12),
    ("polar double per call >= 5x Eigen (kappa <= 1e3), err <= 1e-12", "polar_stretch/double/1024", "rota", "eigen", 5,
     "back_err", 1e-12),
    ("polar double per call >= 5x Eigen (near rotations), err <= 1e-12", "polar_near_rotation/double/1024", "rota",
     "eigen", 5, "back_err", 1e-12),
]


def error_columns(group):
    return ERROR_COLUMNS["polar" if group.startswith("polar") else "slerp"] if (
        group.startswith("polar") or group.startswith("slerp")) else [("max_err", "max error"),
                                                                      ("mean_err", "mean error")]


def memcpy_bandwidth(rows):
    for r in rows.values():
        if r["group"].startswith("memory/") and r.get("bytes_per_second"):
            return r["bytes_per_second"]
    return None


def markdown(context, rows, compile_cost):
    out = []
    out.append("# rota benchmarks\n")
    out.append(f"Machine: {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz; "
               f"run {context.get('date', '')}.\n")
    out.append("Ratios are times of GLM (or Eigen) divided by the variant's time, measured in this one run on the "
               "same inputs; > 1 means faster. Errors are measured on the same inputs (see bench/README.md for "
               "what each error is).\n")
    bandwidth = memcpy_bandwidth(rows)
    groups = OrderedDict()
    for name, r in rows.items():
        groups.setdefault(r["group"], []).append(r)
    lookup = {(r["group"], r["variant"]): r for r in rows.values()}
    if any(g in groups for _, g, *_ in TARGETS):
        out.append("\n## Targets (issue 7)\n")
        out.append("| target | ratio | error | met |\n|---|---:|---:|---|")
        for what, group, variant, base, minimum, key, limit in TARGETS:
            r, b = lookup.get((group, variant)), lookup.get((group, base))
            if not r or not b or not r["ns"] or not b["ns"]:
                continue
            ratio = b["ns"] / r["ns"]
            err = r.get(key)
            shown = fmt_err(err)
            if limit == "baseline":
                limit = b.get(key)
                shown += f" ({base}: {fmt_err(limit)})"
            ok = ratio >= minimum and (limit is None or (err is not None and err <= limit))
            out.append(f"| {what} | {ratio:.1f}x | {shown} | {'yes' if ok else 'no'} |")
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
        errors = error_columns(group)
        streaming = any(m.get("bytes_per_second") for m in members)
        header = "| variant | ns / op | vs GLM | vs Eigen | " + " | ".join(label for _, label in errors) + " |"
        rule = "|---|---:|---:|---:|" + "---:|" * len(errors)
        if streaming:
            header += " GB/s | time / memcpy bound |"
            rule += "---:|---:|"
        out.append(header + "\n" + rule)
        for m in members:
            ns = m["ns"]
            if not ns:
                out.append(f"| {m['variant']} |" + " |" * (3 + len(errors) + (2 if streaming else 0)))
                continue
            line = (f"| {m['variant']} | {ns:.2f} | {fmt_ratio(glm, ns)} | {fmt_ratio(eigen, ns)} | " +
                    " | ".join(fmt_err(m.get(key)) for key, _ in errors) + " |")
            if streaming:
                bps = m.get("bytes_per_second")
                # the bound: this operation's bytes moved at the memcpy rate measured in the same run
                bound = f"{bandwidth / bps:.2f}x" if bps and bandwidth else ""
                line += f" {bps / 1e9:.1f} | {bound} |" if bps else " | |"
            out.append(line)
    if bandwidth:
        out.append(f"\nmemcpy bandwidth in this run (read + write): {bandwidth / 1e9:.1f} GB/s; "
                   "\"time / memcpy bound\" is the operation's time over the time memcpy takes to move its bytes "
                   "(1.00x = at the bandwidth bound).\n")
    if compile_cost:
        out.append("\n## Compile cost of the include\n")
        out.append(f"`{compile_cost['command']}`, median of {compile_cost['runs']} runs each.\n")
        out.append("| translation unit | seconds | preprocessed lines |\n|---|---:|---:|")
        for tu in compile_cost["units"]:
            out.append(f"| {tu['name']} | {tu['seconds']:.3f} | {tu['lines']} |")
    return "\n".join(out) + "\n"


def svg_chart(rows, path):
    """Horizontal bars: each variant's speed relative to GLM in its group, or to Eigen where the group has no
    GLM variant (polar: GLM has no polar decomposition), log scale."""
    bars = []
    groups = OrderedDict()
    for name, r in rows.items():
        groups.setdefault(r["group"], []).append(r)
    for group, members in groups.items():
        by_variant = {m["variant"]: m for m in members}
        base_name = "glm" if by_variant.get("glm", {}).get("ns") else "eigen"
        base = by_variant.get(base_name, {}).get("ns")
        if not base:
            continue
        for m in members:
            if m["ns"]:
                bars.append((f"{group} {m['variant']} (vs {base_name})", base / m["ns"], m["variant"]))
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
             f'<text x="10" y="20" font-size="14">Speed relative to GLM (polar: to Eigen) in the same run '
             f'(log scale; 1 = the baseline)</text>']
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
