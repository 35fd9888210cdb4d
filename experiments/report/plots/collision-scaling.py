#!/usr/bin/env python3
"""The appendix's scaling figure from `replan_bench --benchmark_filter=Scaling`.

Usage: collision-scaling.py DIR, where DIR/collision-scaling.json is the benchmark's
output (--benchmark_format=json, any --benchmark_repetitions: medians are taken). Writes
DIR/figures/data/collision-scaling-*.dat and DIR/figures/collision-scaling.{pdf,svg},
which `replan paper DIR` sets in the appendix."""
import json
import pathlib
import subprocess
import sys


def cpu_nanoseconds(benchmarks):
    """Median CPU time in ns per benchmark name (without the aggregate's suffix)."""
    units = {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}
    times = {}
    aggregated = {b["run_name"] for b in benchmarks if b.get("run_type") == "aggregate"}
    for b in benchmarks:
        name = b.get("run_name", b["name"])
        if name in aggregated and b.get("aggregate_name") != "median":
            continue
        times[name] = b["cpu_time"] * units[b["time_unit"]]
    return times


def series(times, family, argument):
    """(argument value, ns) pairs of a family, in increasing argument order."""
    points = []
    for name, ns in times.items():
        parts = name.split("/")
        if parts[0] != family:
            continue
        values = dict(p.split(":") for p in parts[1:] if ":" in p)
        points.append((values, parts, ns))
    return points


def block(title, rows):
    return "# " + title + "\n\"x\" \"" + title + "\"\n" + "".join(f"{x} {y}\n" for x, y in sorted(rows)) + "\n\n"


def main():
    folder = pathlib.Path(sys.argv[1])
    times = cpu_nanoseconds(json.loads((folder / "collision-scaling.json").read_text())["benchmarks"])
    data = folder / "figures" / "data"
    data.mkdir(parents=True, exist_ok=True)

    static = ""
    for family, title in [("ScalingStaticIsFree", "is_free"), ("ScalingStaticFirstContact", "first_contact")]:
        static += block(title, [(int(parts[1]), ns) for _, parts, ns in series(times, family, None)])
    (data / "collision-scaling-static.dat").write_text(static)

    moving = ""
    tick = ""
    for scaled, where in [("0", "map 1's size"), ("1", "density of map 1")]:
        for family, title in [("ScalingMovingIsFree", "is_free"), ("ScalingMovingFirstContact", "first_contact"),
                              ("ScalingMovingLinearScanIsFree", "linear scan")]:
            rows = [(int(v["moving"]), ns) for v, _, ns in series(times, family, None) if v["scaled"] == scaled]
            moving += block(f"{title}, {where}", rows)
        rows = [(int(v["moving"]), ns / 1e3) for v, _, ns in series(times, "ScalingMovingTick", None)
                if v["scaled"] == scaled]
        tick += block(where, rows)
    (data / "collision-scaling-moving.dat").write_text(moving)
    (data / "collision-scaling-tick.dat").write_text(tick)

    plots = pathlib.Path(__file__).resolve().parent
    subprocess.run(["gnuplot", "-e", f"plots='{plots}'; styles='1'", str(plots / "collision-scaling.gp")],
                   cwd=folder / "figures", check=True)


if __name__ == "__main__":
    main()
