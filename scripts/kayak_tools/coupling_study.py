"""The coupling error of the split system (KayakPaddler + AirBrakeErgometer) against the
monolith at three communication steps: a markdown table for docs/COUPLING.md.

    python -m kayak_tools.coupling_study [--duration S] [--steps H1,H2,...] [--output FILE]

Each step runs the monolith, the split system with the fixed-step master of
kayak_tools.split (which follows the declared dependencies: the paddler's inverse dynamics
gets the ergometer's forces of the same instant) and the split system through libcosim (its
Jacobi algorithm: both sides step in parallel)."""
from __future__ import annotations

import argparse
import sys
import time

from . import split


def rows(duration, steps):
    out = []
    for h in steps:
        t0 = time.perf_counter()
        mono = split.run_monolith(duration, h)
        master = split.compare(split.run_master(duration, h), mono)
        lc = split.compare(split.run_libcosim(split.DEFAULT_SSP, duration, h), mono,
                           jacobi=True)
        out.append((h, master, lc, time.perf_counter() - t0))
        print(f"coupling-study: h = {h:g} s done in {out[-1][3]:.1f} s", file=sys.stderr)
    return out


def table(results, duration) -> str:
    head = ("| step h | trolley position | peak tension | mean rope power | mode switches "
            "split / monolith | switch time | joint torques (points left out) | libcosim: "
            "trolley position | libcosim: switch time | libcosim: joint torques (points left "
            "out) |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for h, m, lc, _ in results:
        lines.append(
            f"| {1e3 * h:g} ms | {1e3 * m['trolley_position']:.3f} mm "
            f"| {100 * m['peak_tension']:.3f} % | {100 * m['mean_rope_power']:.3f} % "
            f"| {m['switches_split']} / {m['switches_monolith']} "
            f"| {1e3 * m['switch_time']:.3f} ms "
            f"| {100 * m['joint_torque']:.2f} % ({m['torque_points_left_out']}) "
            f"| {1e3 * lc['trolley_position']:.3f} mm | {1e3 * lc['switch_time']:.2f} ms "
            f"| {100 * lc['joint_torque']:.2f} % ({lc['torque_points_left_out']}) |")
    v = split.engine_versions()
    lines.append("")
    lines.append(f"{duration:g} s of the default scenario; bounds at 1 ms: trolley position 1 mm, "
                 "peak tensions 3 %, mean rope power 1 %, the same mode switches each within "
                 "2 ms, joint torques 5 % of their peak. libcosim "
                 f"{v['libcosim']} (libcosimpy {v['libcosimpy']}).")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="scripts/coupling-study", description=__doc__.split("\n\n")[0])
    p.add_argument("--duration", type=float, default=10.0)
    p.add_argument("--steps", default="0.001,0.0005,0.00025")
    p.add_argument("--output", default=None, help="also write the table to this file")
    a = p.parse_args(argv)
    steps = [float(x) for x in a.steps.split(",")]
    t = table(rows(a.duration, steps), a.duration)
    print(t)
    if a.output:
        with open(a.output, "w") as f:
            f.write(t + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
