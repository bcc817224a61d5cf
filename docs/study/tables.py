"""Markdown tables from `nav-robot study --json` output (docs/study/README.md).

    python3 docs/study/tables.py study.json > docs/study/untuned.md
Prints, per family and level, the type-1 arm's success with its Wilson 95 %
interval and for each FOU scale its success, interval, difference to type-1
and McNemar's exact p; then the mean SPL and smoothness (sum |dtheta|) per arm."""
import json
import sys

d = json.load(open(sys.argv[1]))
cells = d["cells"]
scales = d["scales"]
print(f"IT2 specs: `{d['it2']}`; type-1 arm: {d['type1']}; {d['episodes']} paired "
      f"{d['split']} episodes per cell, seed {d['seed']}, {d['seconds']:.0f} s.\n")
head = "| family | level | " + " | ".join(
    "type-1 (FOU 0)" if s == 0 else f"FOU {s}: success, Δ, p" for s in scales) + " |"
print(head)
print("|" + "---|" * (2 + len(scales)))
for c0 in [c for c in cells if c["scale"] == 0]:
    row = [c for c in cells if c["family"] == c0["family"] and c["level"] == c0["level"]]
    out = [c0["family"], f"{c0['level']:g}"]
    for c in row:
        r = c["success"]
        ci = f"{r['rate']:.3f} [{r['lo']:.3f}, {r['hi']:.3f}]"
        if c["scale"] == 0:
            out.append(ci)
        else:
            v = c["vs_type1"]
            dd = 100 * (v["rate_a"]["rate"] - v["rate_b"]["rate"])
            p = v["p_value"]
            ps = f"{p:.3f}" if p >= 0.001 else f"{p:.1e}"
            mark = "**" if p < 0.05 else ""
            out.append(f"{ci}, {mark}{dd:+.1f} pp, p={ps}{mark}")
    print("| " + " | ".join(out) + " |")
print("\nMean SPL / mean Σ|Δθ| (rad) per arm:\n")
print("| family | level | " + " | ".join(f"FOU {s}" for s in scales) + " |")
print("|" + "---|" * (2 + len(scales)))
for c0 in [c for c in cells if c["scale"] == 0]:
    row = [c for c in cells if c["family"] == c0["family"] and c["level"] == c0["level"]]
    print("| " + " | ".join([c0["family"], f"{c0['level']:g}"] +
          [f"{c['mean_spl']:.3f} / {c['mean_turn_rad']:.1f}" for c in row]) + " |")
