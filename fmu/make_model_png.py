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
    x0 = 0.35
    ax.add_patch(Rectangle((x0 - 0.2, -0.22), 1.0, 0.08, color="tab:brown"))
    ax.add_patch(Circle((x0 - 0.1, -0.25), 0.03, color="k"))
    ax.add_patch(Circle((x0 + 0.7, -0.25), 0.03, color="k"))
    ax.plot([x0 + 0.72, x0 + 0.8], [-0.14, 0.1], color="tab:brown", lw=4)
    # bungee
    ax.plot([-0.45, x0 - 0.2], [-0.18, -0.18], color="tab:green", lw=1.5, ls=(0, (3, 1)))
    ax.text(-0.2, -0.13, "bungee", color="tab:green", fontsize=7, ha="center")
    # paddler (stick figure)
    hip = (x0, 0.0)
    knee = (x0 + 0.42, 0.32)
    ankle = (x0 + 0.72, -0.1)
    shoulder = (x0 + 0.1, 0.55)
    elbow = (x0 + 0.4, 0.55)
    hand = (x0 + 0.65, 0.45)
    head = (x0 + 0.14, 0.75)
    for a, b in [(hip, knee), (knee, ankle), (hip, shoulder), (shoulder, elbow), (elbow, hand)]:
        ax.plot([a[0], b[0]], [a[1], b[1]], color="tab:blue", lw=3, solid_capstyle="round")
    ax.add_patch(Circle(head, 0.09, color="tab:blue"))
    # paddle
    ax.plot([hand[0] - 0.35, hand[0] + 0.55], [hand[1] + 0.55, hand[1] - 0.3], color="k", lw=2)
    tip = (hand[0] + 0.55, hand[1] - 0.3)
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
