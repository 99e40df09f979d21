#!/usr/bin/python3
"""Merges the sweep's per-map results (bench/generalisation.sh) into one report: SR / SPL /
CFT by bin per map (the mean over its test seeds), the mean over maps, the worst map, whether
each map meets the targets (SR >= 0.90 / 0.90 / 0.90 / 0.85, SPL >= 0.65, CFT >= 0.95, O4A above
every baseline in every bin), and the cost in CPU minutes per map and per 100 m².

usage: bench/generalisation_merge.py RESULT.json [RESULT.json …] --out DIR   (DIR/sweep.md, DIR/sweep.json)
"""
import argparse
import json
import os
import sys

BINS = ["easy", "medium", "hard", "very_hard"]
TARGET_SR = {"easy": 0.90, "medium": 0.90, "hard": 0.90, "very_hard": 0.85}
TARGET_SPL, TARGET_CFT = 0.65, 0.95


def mean(values):
    return sum(values) / len(values)


def summarise(result, path):
    seeds = result["seeds"]
    if not seeds:
        sys.exit(f"{path}: no evaluated seed")
    methods = sorted(set.intersection(*(set(r) for r in seeds.values())))
    if "o4a" not in methods:
        sys.exit(f"{path}: no o4a rows")
    per = {m: {b: {k: mean([seeds[s][m][b][k] for s in seeds]) for k in ("sr", "spl")} for b in BINS + ["overall"]}
           for m in methods}
    cft = mean([seeds[s]["o4a"]["overall"]["cft"] for s in seeds])
    o4a = per["o4a"]
    baselines = [m for m in methods if m != "o4a"]
    misses = [f"{b} SR {o4a[b]['sr']:.3f} < {TARGET_SR[b]}" for b in BINS if o4a[b]["sr"] < TARGET_SR[b]]
    if o4a["overall"]["spl"] < TARGET_SPL:
        misses.append(f"SPL {o4a['overall']['spl']:.3f} < {TARGET_SPL}")
    if cft < TARGET_CFT:
        misses.append(f"CFT {cft:.3f} < {TARGET_CFT}")
    for m in baselines:
        beaten = [b for b in BINS if per[m][b]["sr"] >= o4a[b]["sr"]]
        if beaten:
            misses.append(f"not above {m} in {', '.join(beaten)}")
    cpu_min = sum(step["cpu_s"] for step in result["steps"].values()) / 60.0
    return {
        "map": result["map"], "config": result["config"], "commit": result["commit"],
        "navigable_m2": result["navigable_m2"], "frames": result["frames"], "seeds": sorted(seeds),
        "o4a": o4a, "cft": cft, "baselines": {m: per[m] for m in baselines},
        "cpu_minutes": cpu_min, "cpu_minutes_per_100m2": 100.0 * cpu_min / result["navigable_m2"],
        "meets_targets": not misses, "misses": misses,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    rows = []
    for path in args.results:
        try:
            rows.append(summarise(json.load(open(path)), path))
        except (OSError, json.JSONDecodeError, KeyError) as e:
            sys.exit(f"{path}: cannot read a sweep result ({e})")
    overall = {b: mean([r["o4a"][b]["sr"] for r in rows]) for b in BINS + ["overall"]}
    worst = min(rows, key=lambda r: r["o4a"]["overall"]["sr"])
    summary = {
        "maps": len(rows), "commits": sorted({r["commit"] for r in rows}), "configs": sorted({r["config"] for r in rows}),
        "mean_sr": overall, "mean_spl": mean([r["o4a"]["overall"]["spl"] for r in rows]),
        "worst_map": worst["map"], "worst_sr": worst["o4a"]["overall"]["sr"],
        "worst_gap": overall["overall"] - worst["o4a"]["overall"]["sr"],
        "maps_meeting_targets": sum(r["meets_targets"] for r in rows),
        "cpu_minutes_per_map": mean([r["cpu_minutes"] for r in rows]),
        "cpu_minutes_per_100m2": mean([r["cpu_minutes_per_100m2"] for r in rows]),
    }
    os.makedirs(args.out, exist_ok=True)
    json.dump({"summary": summary, "maps": rows}, open(os.path.join(args.out, "sweep.json"), "w"), indent=1)
    lines = [f"# Generalisation sweep: {len(rows)} maps, config {', '.join(summary['configs'])}, "
             f"commit {', '.join(summary['commits'])}", "",
             "O4A, mean over the test seeds of each map. Targets: SR ≥ 0.90 / 0.90 / 0.90 / 0.85, SPL ≥ 0.65, "
             "CFT ≥ 0.95, above every baseline in every bin.", "",
             "| map | m² | frames | easy | medium | hard | very hard | SR | SPL | CFT | CPU min | targets |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in sorted(rows, key=lambda r: r["o4a"]["overall"]["sr"]):
        o = r["o4a"]
        lines.append(f"| `{r['map']}` | {r['navigable_m2']:.0f} | {r['frames'] or ''} | "
                     + " | ".join(f"{o[b]['sr']:.3f}" for b in BINS)
                     + f" | {o['overall']['sr']:.3f} | {o['overall']['spl']:.3f} | {r['cft']:.3f} | "
                     f"{r['cpu_minutes']:.1f} | {'met' if r['meets_targets'] else '; '.join(r['misses'])} |")
    lines += ["", f"Mean over maps: SR {' / '.join(f'{overall[b]:.3f}' for b in BINS)}, overall {overall['overall']:.3f}, "
              f"SPL {summary['mean_spl']:.3f}. Worst map: `{worst['map']}` at {summary['worst_sr']:.3f} "
              f"({summary['worst_gap']:.3f} below the mean). {summary['maps_meeting_targets']} of {len(rows)} maps meet "
              f"every target. Cost: {summary['cpu_minutes_per_map']:.0f} CPU minutes a map, "
              f"{summary['cpu_minutes_per_100m2']:.0f} per 100 m² of navigable space.", ""]
    open(os.path.join(args.out, "sweep.md"), "w").write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
