#!/usr/bin/env python3
"""Draws fmu/model.png, the FMU's schematic: side view of the kayak ergometer (rail, trolley
with seat and footrest, bungee, paddler, paddle, rope, air-brake flywheel and pulleys) with
the frame W and the main variables. Run from the repository root:

    .venv/bin/python fmu/make_model_png.py
"""
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyArrowPatch, Rectangle  # noqa: E402

OUT = pathlib.Path(__file__).with_name("model.png")
X0 = 0.35  # trolley position in the drawing


def paddler():
    """The stick figure's points: both hands hold the paddle shaft, which passes through
    the two grips (the far arm, drawn lighter, holds the upper grip)."""
    p = {
        "hip": (X0, 0.0),
        "knee": (X0 + 0.42, 0.32),
        "ankle": (X0 + 0.72, -0.1),
        "shoulder": (X0 + 0.1, 0.55),
        "elbow": (X0 + 0.4, 0.55),
        "hand": (X0 + 0.65, 0.45),
        "head": (X0 + 0.14, 0.75),
        "elbow_far": (X0 + 0.3, 0.68),
    }
    # the shaft: through the near hand, 0.55 per unit of x downwards to the blade tip
    ux, uy = 0.9, -0.85
    n = (ux * ux + uy * uy) ** 0.5
    ux, uy = ux / n, uy / n
    hx, hy = p["hand"]
    p["grip_far"] = (hx - 0.42 * ux, hy - 0.42 * uy)
    p["shaft_top"] = (hx - 0.62 * ux, hy - 0.62 * uy)
    p["tip"] = (hx + 0.62 * ux, hy + 0.62 * uy)
    return p


def distance_to_shaft(point, p=None):
    """Distance from `point` to the shaft segment of the drawing."""
    p = p or paddler()
    (ax, ay), (bx, by) = p["shaft_top"], p["tip"]
    px, py = point
    dx, dy = bx - ax, by - ay
    s = max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
    return ((ax + s * dx - px) ** 2 + (ay + s * dy - py) ** 2) ** 0.5


def main():
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
    ax.set_xlim(-0.6, 2.8)
    ax.set_ylim(-0.45, 1.45)
    ax.set_aspect("equal")
    ax.axis("off")
    # frame and rail
    ax.add_patch(Rectangle((-0.5, -0.38), 3.1, 0.06, color="0.35"))
    ax.plot([0.0, 1.2], [-0.24, -0.24], color="0.2", lw=3)
    ax.text(0.6, -0.31, "rail 0-1.2 m", ha="center", va="top", fontsize=7)
    # trolley
    x0 = X0
    ax.add_patch(Rectangle((x0 - 0.2, -0.22), 1.0, 0.08, color="tab:brown"))
    ax.add_patch(Circle((x0 - 0.1, -0.25), 0.03, color="k"))
    ax.add_patch(Circle((x0 + 0.7, -0.25), 0.03, color="k"))
    ax.plot([x0 + 0.72, x0 + 0.8], [-0.14, 0.1], color="tab:brown", lw=4)
    # bungee
    ax.plot([-0.45, x0 - 0.2], [-0.18, -0.18], color="tab:green", lw=1.5, ls=(0, (3, 1)))
    ax.text(-0.2, -0.13, "bungee", color="tab:green", fontsize=7, ha="center")
    # paddler (stick figure)
    p = paddler()
    for a, b in [("shoulder", "elbow_far"), ("elbow_far", "grip_far")]:
        ax.plot([p[a][0], p[b][0]], [p[a][1], p[b][1]], color="tab:blue", alpha=0.45, lw=3,
                solid_capstyle="round")
    for a, b in [("hip", "knee"), ("knee", "ankle"), ("hip", "shoulder"),
                 ("shoulder", "elbow"), ("elbow", "hand")]:
        ax.plot([p[a][0], p[b][0]], [p[a][1], p[b][1]], color="tab:blue", lw=3,
                solid_capstyle="round")
    ax.add_patch(Circle(p["head"], 0.09, color="tab:blue"))
    # paddle: the shaft passes through both grips
    ax.plot([p["shaft_top"][0], p["tip"][0]], [p["shaft_top"][1], p["tip"][1]], color="k", lw=2)
    for g in ("hand", "grip_far"):
        assert distance_to_shaft(p[g], p) < 1e-12, g
        ax.add_patch(Circle(p[g], 0.025, color="tab:blue", zorder=3))
    tip = p["tip"]
    # air brake
    brake = (2.35, 0.3)
    ax.add_patch(Circle(brake, 0.28, fill=False, lw=2, color="tab:red"))
    ax.add_patch(Circle(brake, 0.05, color="tab:red"))
    ax.text(brake[0], brake[1] + 0.34, "air brake\n(flywheel, fan,\n2 pulleys + freewheels)",
            ha="center", va="bottom", fontsize=7, color="tab:red")
    ax.plot([brake[0], brake[0]], [-0.32, brake[1]], color="0.35", lw=3)
    # rope
    ax.plot([tip[0], brake[0] - 0.05], [tip[1], brake[1] - 0.05], color="tab:orange", lw=1.5)
    ax.text(1.65, 0.05, "rope", color="tab:orange", fontsize=7)
    # frame W
    o = (-0.45, 0.95)
    ax.add_patch(FancyArrowPatch(o, (o[0] + 0.3, o[1]), arrowstyle="->", mutation_scale=10))
    ax.add_patch(FancyArrowPatch(o, (o[0], o[1] + 0.3), arrowstyle="->", mutation_scale=10))
    ax.text(o[0] + 0.32, o[1], "x", va="center", fontsize=8)
    ax.text(o[0], o[1] + 0.33, "z", ha="center", fontsize=8)
    ax.text(o[0] + 0.05, o[1] - 0.1, "W (y to the left)", fontsize=6)
    # trolley position
    ax.add_patch(FancyArrowPatch((0.0, -0.05), (x0, -0.05), arrowstyle="->", mutation_scale=8, color="0.3"))
    ax.text(0.17, -0.03, "q26", fontsize=7, ha="center", va="bottom")
    ax.set_title("KayakErgometer: paddler on a sliding trolley driving an air brake", fontsize=9)
    fig.tight_layout()
    fig.savefig(OUT, metadata={"Software": None})
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
