#!/usr/bin/env python3
"""Turns rota_bench's JSON (and the compile-cost JSON) into a table and a bar chart.

Benchmarks are named "<operation>/<scalar>/<count>/<variant>". Within each group (everything but
the variant) every variant's time per operation is compared with the "glm" and "eigen" variants of
the same group, from the same run: ratio = their time / this time (> 1 means faster than them).
With repetitions, the median is used.

--core NAME JSON DESCRIPTION (repeatable) adds the everyday operations of bench_core.cpp from one build
each (scripts/bench runs g++ and clang++ at -O2 and -O2 -march=x86-64-v3): per operation rota's time, GLM's,
Eigen's, rota's ratio to the faster of the two and the target of issue 19, and the measured errors.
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


# The everyday operations of bench_core.cpp: (group, label, target at -O2, target at -O2 -march=x86-64-v3),
# the ratio being rota's speed over the faster of GLM and Eigen in the same run (issue 19; 1.0 where the
# issue names the operation without a figure).
CORE_OPS = [
    ("mat3_product", "mat3 · mat3", 1.0, 1.0),
    ("mat4_product", "mat4 · mat4", 1.1, 2.0),
    ("mat3_vec3", "mat3 · vec3", 1.6, 1.6),
    ("mat4_vec4", "mat4 · vec4", 1.0, 1.0),
    ("transform_point", "transform_point", 1.0, 1.0),
    ("quat_product", "quat · quat", 1.0, 1.0),
    ("rotate", "rotate(q, v)", 1.1, 1.0),
    ("quat_to_mat3", "quat → mat3", 1.15, 1.0),
    ("mat3_to_quat", "mat3 → quat", 1.0, 1.0),
    ("quat_to_mat4", "quat → mat4", 1.0, 1.0),
    ("trs", "trs(t, q, s)", 1.0, 1.0),
    ("normalize", "normalize(q)", 1.0, 1.0),
    ("nlerp", "nlerp", 1.0, 1.0),
    ("quat_inverse", "inverse(q)", 1.0, 1.0),
    ("mat3_inverse", "inverse(mat3)", 1.0, 1.0),
    ("mat4_inverse", "inverse(mat4)", 1.0, 1.0),
    ("affine_inverse", "affine_inverse", 1.0, 1.0),
    ("slerp", "slerp (no target: for nlerp's and slerp_fast's speed against it)", None, None),
]


def core_lookup(path):
    _, rows = load_benchmarks(path)
    table = {}
    for r in rows.values():
        op = r["group"].split("/")[0]
        table[(op, r["variant"])] = r
    return table


def core_cell(table, op, variant, key="ns"):
    r = table.get((op, variant))
    return None if r is None else r.get(key)


def core_markdown(builds):
    """builds: [(name, json path, description)]; names end in -O2 or -v3 and start with the compiler."""
    out = ["\n## Everyday operations (issue 19)\n",
           "ns per operation (median of the repetitions), 1024 float elements in cache, per-call loops; ratio = the "
           "faster of GLM and Eigen over rota, in the same run of the same binary (> 1: rota is faster). Target: "
           "issue 19's ratio for that build.\n"]
    tables = [(name, core_lookup(path), description) for name, path, description in builds]
    met = total = 0
    missed = []
    compilers = []
    for name, _, _ in tables:
        compiler = name.rsplit("-", 1)[0]
        if compiler not in compilers:
            compilers.append(compiler)
    for compiler in compilers:
        group = [(name, t, d) for name, t, d in tables if name.rsplit("-", 1)[0] == compiler]
        out.append(f"\n### {compiler}\n")
        for name, _, description in group:
            out.append(f"- `{name}`: {description}")
        header = "\n| operation |"
        rule = "|---|"
        for name, _, _ in group:
            header += f" {name} rota | GLM | Eigen | ratio | target |"
            rule += "---:|---:|---:|---:|---|"
        out.append(header + "\n" + rule)
        variants = []
        for op, label, _, _ in CORE_OPS:
            variants.append((op, label, "rota"))
            extra = sorted({v for t in (x[1] for x in group) for (o, v) in t if o == op and v.startswith("rota_")})
            variants.extend((op, f"{label}, `{v}`", v) for v in extra)
        targets = {op: (o2, v3) for op, _, o2, v3 in CORE_OPS}
        for op, label, variant in variants:
            line = f"| {label} |"
            for name, t, _ in group:
                ns = core_cell(t, op, variant)
                glm, eigen = core_cell(t, op, "glm"), core_cell(t, op, "eigen")
                base = min(x for x in (glm, eigen) if x) if (glm or eigen) else None
                ratio = base / ns if base and ns else None
                target = targets[op][1 if name.endswith("-v3") else 0]
                fmt = lambda x: "" if x is None else f"{x:.2f}"
                if variant == "rota" and ratio is not None and target is not None:
                    total += 1
                    ok = ratio >= target
                    met += ok
                    if not ok:
                        missed.append(f"{label} ({name}: {ratio:.2f}x < {target}x)")
                    verdict = f"≥ {target}: {'met' if ok else '**no**'}"
                else:
                    verdict = ""
                line += (f" {fmt(ns)} | {fmt(glm) if variant == 'rota' else ''} | "
                         f"{fmt(eigen) if variant == 'rota' else ''} | "
                         f"{'' if ratio is None else f'{ratio:.2f}x'} | {verdict} |")
            out.append(line)
        out.append("\nmax error against long double (absolute; relative to the largest element for trs, "
                    "transform_point and the inverses; mat3 → quat: q or −q, whichever is nearer):\n")
        header = "| operation |"
        rule = "|---|"
        for name, _, _ in group:
            header += f" {name} rota | GLM | Eigen |"
            rule += "---:|---:|---:|"
        out.append(header + "\n" + rule)
        for op, label, variant in variants:
            line = f"| {label} |"
            for name, t, _ in group:
                line += f" {fmt_err(core_cell(t, op, variant, 'max_err'))} |"
                if variant == "rota":
                    line += (f" {fmt_err(core_cell(t, op, 'glm', 'max_err'))} | "
                             f"{fmt_err(core_cell(t, op, 'eigen', 'max_err'))} |")
                else:
                    line += " | |"
            out.append(line)
    out.append(f"\nTargets met: {met} of {total}." + (" Missed: " + "; ".join(missed) + "." if missed else ""))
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
    parser.add_argument("bench_json", nargs="?", help="rota_bench's JSON (the full suite)")
    parser.add_argument("--compile-cost", help="JSON written by scripts/compile_cost.py")
    parser.add_argument("--core", nargs=3, action="append", default=[], metavar=("NAME", "JSON", "DESCRIPTION"),
                        help="rota_bench_core's JSON from one build (repeatable)")
    parser.add_argument("--markdown", help="write the table here")
    parser.add_argument("--svg", help="write the bar chart here")
    args = parser.parse_args()
    text = ""
    rows = {}
    if args.bench_json:
        context, rows = load_benchmarks(args.bench_json)
        compile_cost = None
        if args.compile_cost:
            with open(args.compile_cost) as f:
                compile_cost = json.load(f)
        text = markdown(context, rows, compile_cost)
    if args.core:
        text += core_markdown(args.core)
    sys.stdout.write(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    if args.svg and rows:
        svg_chart(rows, args.svg)


if __name__ == "__main__":
    main()
