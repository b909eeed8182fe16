"""The numbers and the figure of a run, from its output columns (importable: scripts/simulate,
scripts/sweep and the tests use the same functions).

Analysis window (the figures are taken over whole cycles late in the run, once the
flywheel and the trolley have settled):
the last n whole cycles ending at the last sample, n = floor(min(window, duration/2) / T),
at least 1 (T = 120 / stroke rate); the whole run when it is shorter than one cycle. The
window's samples are those with t >= t_end - n T - 1e-9. Integrals are trapezoidal over those
samples; means divide by the time they span; work "per cycle" = mean power x T; counts
(mode changes between consecutive samples, catches = changes into mode 1 or 2, brake.eventCount
increments) per cycle = count in the window / n.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .fmu_run import JOINT_NAMES

# joints with a torque output (q2..q22), by region
REGIONS = {
    "legs": JOINT_NAMES[1:7],     # q2..q7
    "trunk": JOINT_NAMES[7:10],   # q8..q10
    "arms": JOINT_NAMES[10:22],   # q11..q22
}


@dataclass(frozen=True)
class Target:
    """One row of the summary table.

    kind: "literature" (a published value, cited by name in `source`: judged in the default
    scenario, which models the measured paddling; "ref" in other runs), "scenario" (a check
    of the default scenario: judged only there, "n/a" in other runs), "plausibility" (a
    physical or model-validity bound, judged in every run) or "info" (shown, never judged). lo/hi: the accepted range (None: not judged); `bounds`, if given, computes it
    from the run's metrics instead (e.g. the measured stroke rate against the set one)."""

    label: str
    unit: str
    lo: float | None = None
    hi: float | None = None
    kind: str = "info"
    source: str = ""
    bounds: Callable[[dict], tuple[float, float]] | None = field(default=None, compare=False)

    def range_for(self, metrics):
        if self.bounds is not None:
            return self.bounds(metrics)
        return self.lo, self.hi

    def judged_in(self, default_scenario: bool) -> bool:
        return self.kind == "plausibility" or (
            self.kind in ("literature", "scenario") and default_scenario)


KINDS = ("literature", "scenario", "plausibility", "info")

BEGON_SARDAIN = "Begon & Sardain, Simulation of Paddling on Ergometer"
ROPE_FORCE_SOURCE = ("Bonito et al. 2022: 236-244 N (elite, ergometer); Begon's thesis: "
                     "upper 95 % CI above 300 N")
PLAUSIBLE = "plausibility of a seated paddler (model document, section 10)"
THESIS = "Begon, PhD thesis, Tab 8.5"

# metric key -> Target (table order). Add a row here; summarize() must compute its key.
TARGETS = {
    "stroke_rate": Target("stroke rate (set)", "1/min", 92, 92, "scenario",
                          "default task: 92 strokes/min (Begon et al. 2009)"),
    "stroke_rate_measured": Target("stroke rate (catches)", "1/min", kind="plausibility",
                                   source="2 catches per cycle: equals the set rate",
                                   bounds=lambda m: (m["stroke_rate"], m["stroke_rate"])),
    "mean_rope_power": Target("mean rope power", "W", 150, 300, "scenario",
                              "power range of the default scenario"),
    "mean_brake_power": Target("mean brake dissipation", "W"),
    "peak_rope_force_right": Target("peak rope force right", "N", 240, 300, "literature",
                                    ROPE_FORCE_SOURCE),
    "peak_rope_force_left": Target("peak rope force left", "N", 240, 300, "literature",
                                   ROPE_FORCE_SOURCE),
    "trolley_surge_range": Target("trolley surge range", "m", 0.02, 0.30, "plausibility",
                                  f"{BEGON_SARDAIN}: cm to dm"),
    "trolley_peak_acceleration": Target("trolley peak |acceleration|", "m/s2", 1.0, 6.0,
                                        "plausibility",
                                        f"{BEGON_SARDAIN}: of the order of a K1's surge"),
    "shaft_speed_min": Target("shaft speed min", "rad/s"),
    "shaft_speed_max": Target("shaft speed max", "rad/s"),
    "joint_work_positive": Target("joint work positive /cycle", "J", 396, 538, "literature",
                                  f"{THESIS}: 467 ± 71 J"),
    "joint_work_net": Target("joint work net /cycle", "J",
                             source="= rope work + seat and rail friction losses"),
    "rope_work": Target("rope work /cycle", "J"),
    "seat_friction_work": Target("seat yaw friction work /cycle", "J",
                                 source="<= 0: the seat only dissipates"),
    "rail_friction_work": Target("rail friction work /cycle", "J",
                                 source="<= 0: the trolley's rail friction (friction.coulomb)"),
    "legs_work_positive": Target("  legs q2-q7 positive", "J"),
    "trunk_work_positive": Target("  trunk q8-q10 positive", "J"),
    "arms_work_positive": Target("  arms q11-q22 positive", "J"),
    "legs_work_net": Target("  legs q2-q7 net", "J"),
    "trunk_work_net": Target("  trunk q8-q10 net", "J"),
    "arms_work_net": Target("  arms q11-q22 net", "J"),
    "legs_share": Target("  legs share of positive", "%", source=f"{THESIS}: 8 %"),
    "trunk_share": Target("  trunk share of positive", "%", source=f"{THESIS}: 39 %"),
    "arms_share": Target("  arms share of positive", "%", source=f"{THESIS}: 53 %"),
    "mode_switches_per_cycle": Target("mode switches /cycle", "1", 4, 4, "scenario",
                                      "2 catches and 2 releases per cycle"),
    "events_per_cycle": Target("brake events /cycle", "1", 4, 4, "scenario",
                               "brake.eventCount"),
    "seat_force_z_min": Target("seat vertical force min", "N"),
    "seat_force_z_max": Target("seat vertical force max", "N"),
    "feet_force_x_mean": Target("feet fore-aft force mean", "N",
                                source="Begon, PhD thesis: 100-150 N magnitude"),
    "rope_slack_samples": Target("rope slack samples (window)", "1", 0, 0, "plausibility",
                                 "the model's taut ropes: no slack"),
    "com_acc_lateral": Target("CoM acceleration sideways (rel. T)", "m/s2", 0, 3,
                              "plausibility", PLAUSIBLE),
    "com_acc_total": Target("CoM acceleration |a| (rel. T)", "m/s2", 0, 6, "plausibility",
                            PLAUSIBLE),
    "foot_force_max": Target("largest per-foot force component", "N", 0, 900,
                             "plausibility", PLAUSIBLE),
    "foot_normal_min": Target("footrest-normal force min", "N", -300, 865, "literature",
                              "Begon's thesis: footrest measured about -300..865 N"),
    "foot_normal_max": Target("footrest-normal force max", "N", -300, 865, "literature",
                              "Begon's thesis: footrest measured about -300..865 N"),
    "seat_force_z_min_ok": Target("seat vertical force min >= 0", "N", 0, math.inf,
                                  "plausibility", "a seat cannot pull"),
    "torque_max": Target("largest joint torque", "N.m", 0, 300, "plausibility",
                         "above the strongest athletes' hip and knee torques"),
    "hip_knee_torque_max": Target("largest hip/knee torque", "N.m", 0, 250, "plausibility",
                                  "aim for the legs"),
    "contact_violation_max": Target("contact constraints violated by", "N", 0, 0,
                                    "plausibility", "unilateral seat, friction, strap"),
    "ik_conditioning_min": Target("IK conditioning min", "1",
                                  source="smallest reduced-Hessian eigenvalue; 0 at a fold"),
}

EVENT_KEYS = ["event_count", "ik_jumps", "ik_artefacts", "rope_slack_any", "seat_lift_any",
              "task_residual_max", "warnings"]


def window_mask(t, cycle_period, window=5.0):
    """(mask, n_cycles, t_start, t_end) of the analysis window (module docstring)."""
    t = np.asarray(t)
    t_end = float(t[-1])
    duration = t_end - float(t[0])
    if duration < cycle_period:
        return np.ones(len(t), bool), duration / cycle_period, float(t[0]), t_end
    n = max(1, math.floor(min(window, duration / 2) / cycle_period + 1e-9))
    n = min(n, math.floor(duration / cycle_period + 1e-9))
    t_start = t_end - n * cycle_period
    return t >= t_start - 1e-9, n, t_start, t_end


def _trapz(y, t):
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)))


#: constraint slack [N or N m] below which a contact limit counts as active (the contact
#: solver meets an active limit to rounding; an inactive one is far from it)
ACTIVE_SLACK = 1e-3

#: contact.footrest.angle [rad] of a run whose parameters are not given (the model's default)
FOOTREST_ANGLE = 0.6


def footrest_normal(w, side, alpha):
    """n.f [N]: the footrest force on the foot `side` ("Right", "Left") along the footrest
    normal n = (-cos alpha, 0, sin alpha) (docs/MODEL.md, section 9)."""
    return -math.cos(alpha) * w(f"force.foot{side}.x") + math.sin(alpha) * w(f"force.foot{side}.z")


def contact_limit_slacks(w, params):
    """name -> slack samples (>= 0 inside the limit, 0 on it, < 0 beyond it) of every limit of
    the constrained contact model (docs/MODEL.md, section 9), from the outputs `w(name)` in
    N and N m: the unilateral seat F_Sz >= 0, the seat friction pyramid
    |F_Sx|, |F_Sy| <= mu_seat F_Sz, the seat roll capacity |M_Sx| <= d F_Sz, and per foot
    the strap n.f >= -F_strap and the friction pyramid |t_k.f| <= mu_foot (n.f + F_strap),
    with n = (-cos a, 0, sin a), t1 = (0, 1, 0), t2 = (sin a, 0, cos a); the parameters
    from `params` (every contact.* value of the run)."""
    mu_s, d = float(params["contact.seat.friction"]), float(params["contact.seat.rollArm"])
    strap, mu_f, a = (float(params["contact.foot.strapForce"]),
                      float(params["contact.foot.friction"]),
                      float(params["contact.footrest.angle"]))
    fz = w("force.seat.z")
    out = {"seat_unilateral": fz,
           "seat_friction_x": mu_s * fz - np.abs(w("force.seat.x")),
           "seat_friction_y": mu_s * fz - np.abs(w("force.seat.y")),
           "seat_roll": d * fz - np.abs(w("force.seat.momentX"))}
    for side in ("Right", "Left"):
        fx, fy, fzf = (w(f"force.foot{side}.{k}") for k in "xyz")
        normal = footrest_normal(w, side, a) + strap
        out[f"strap_{side.lower()}"] = normal
        out[f"foot_friction_{side.lower()}_lateral"] = mu_f * normal - np.abs(fy)
        out[f"foot_friction_{side.lower()}_along"] = (
            mu_f * normal - np.abs(math.sin(a) * fx + math.cos(a) * fzf))
    return out


def summarize(cols, stroke_rate, window=5.0, warnings=0, default_scenario=True, params=None):
    """The summary numbers of a run. cols: name -> array of the CSV columns (time + outputs).
    warnings: the FMU's warnings, a count or the list of fmu_run.dedup_warnings;
    default_scenario: whether the scenario checks apply (a run of the default scenario);
    params: the run's parameter values (name -> value, every parameter): the footrest angle
    of the footrest-normal force and the contact limits' parameters come from it; without
    it the footrest angle is the default one and there are no contact limits.
    Returns {"window": {...}, "metrics": {...}, "events": {...}, "warnings": [...],
    "default_scenario": bool, "notes": [...], "joint_work": {...}, "contact_limits": {...}
    (the constrained contact model's limits; None with contact.model = 0 or no params)}."""
    warning_list = list(warnings) if not isinstance(warnings, (int, np.integer)) else []
    n_warnings = (sum(w["count"] for w in warning_list) if warning_list
                  else (warnings if isinstance(warnings, (int, np.integer)) else 0))
    t = cols["time"]
    T = 120.0 / stroke_rate
    m, n_cycles, t_start, t_end = window_mask(t, T, window)
    tw = t[m]
    span = float(tw[-1] - tw[0])

    def w(name):
        return cols[name][m]

    def mean(y):
        return _trapz(y, tw) / span

    mt = {}
    mt["stroke_rate"] = float(stroke_rate)
    mode = w("brake.mode").round().astype(int)
    catches = int(np.sum(np.isin(mode[1:], (1, 2)) & (mode[1:] != mode[:-1])))
    per_cycle = 1.0 / n_cycles  # counts in the window -> per cycle
    mt["stroke_rate_measured"] = catches * per_cycle * 60.0 / T  # a catch per stroke
    rope_power = w("power.ropeRight") + w("power.ropeLeft")
    mt["mean_rope_power"] = mean(rope_power)
    mt["mean_brake_power"] = mean(w("power.brake"))
    mt["peak_rope_force_right"] = float(np.max(w("force.ropeRight.tension")))
    mt["peak_rope_force_left"] = float(np.max(w("force.ropeLeft.tension")))
    x = w("trolley.position")
    mt["trolley_surge_range"] = float(np.max(x) - np.min(x))
    mt["trolley_position_min"] = float(np.min(x))
    mt["trolley_position_max"] = float(np.max(x))
    mt["trolley_peak_acceleration"] = float(np.max(np.abs(w("trolley.acceleration"))))
    mt["trolley_peak_velocity"] = float(np.max(np.abs(w("trolley.velocity"))))
    mt["shaft_speed_min"] = float(np.min(w("brake.shaft.speed")))
    mt["shaft_speed_max"] = float(np.max(w("brake.shaft.speed")))
    mt["rope_work"] = mt["mean_rope_power"] * T
    total_pos = total_net = 0.0
    joint_work = {"unit": "J per cycle", "joints": {}, "groups": {}}
    for region, joints in REGIONS.items():
        pos = net = 0.0
        for j in joints:
            p = w(f"joint.{j}.torque") * w(f"joint.{j}.velocity")
            jp, jn = mean(np.maximum(p, 0.0)) * T, mean(np.minimum(p, 0.0)) * T
            joint_work["joints"][j] = {"positive": jp, "negative": jn, "net": jp + jn,
                                       "group": region}
            pos += jp
            net += mean(p) * T
        mt[f"{region}_work_positive"] = pos
        mt[f"{region}_work_net"] = net
        joint_work["groups"][region] = {"positive": pos, "negative": net - pos, "net": net}
        total_pos += pos
        total_net += net
    mt["joint_work_positive"] = total_pos
    mt["joint_work_net"] = total_net
    for region in REGIONS:
        mt[f"{region}_share"] = 100.0 * mt[f"{region}_work_positive"] / total_pos if total_pos else 0.0
    mt["mode_switches_per_cycle"] = float(np.sum(mode[1:] != mode[:-1])) * per_cycle
    ev = w("brake.eventCount")
    mt["events_per_cycle"] = float(ev[-1] - ev[0]) * per_cycle
    mt["seat_force_z_min"] = float(np.min(w("force.seat.z")))
    mt["seat_force_z_max"] = float(np.max(w("force.seat.z")))
    mt["feet_force_x_mean"] = mean(w("force.footRight.x") + w("force.footLeft.x"))
    mt["rope_slack_samples"] = int(np.sum(w("diagnostics.ropeSlack") > 0.5))
    mt["seat_friction_work"] = (mean(w("force.seat.momentZ") * w("joint.pelvisRotation.velocity"))
                                * T) if "force.seat.momentZ" in cols else 0.0
    mt["rail_friction_work"] = mean(w("force.friction") * w("trolley.velocity")) * T
    # plausibility of the motion and the contacts
    acc = [w(f"athlete.com.acceleration.{a}") for a in "xyz"] \
        if "athlete.com.acceleration.x" in cols else [np.zeros(len(tw))] * 3
    mt["com_acc_lateral"] = float(np.max(np.abs(acc[1])))
    mt["com_acc_total"] = float(np.max(np.sqrt(acc[0] ** 2 + acc[1] ** 2 + acc[2] ** 2)))
    feet = [w(f"force.foot{side}.{a}") for side in ("Right", "Left") for a in "xyz"]
    mt["foot_force_max"] = float(max(np.max(np.abs(f)) for f in feet))
    alpha = float(params["contact.footrest.angle"]) if params else FOOTREST_ANGLE
    normal = [footrest_normal(w, side, alpha) for side in ("Right", "Left")]
    mt["foot_normal_min"] = float(min(np.min(n) for n in normal))
    mt["foot_normal_max"] = float(max(np.max(n) for n in normal))
    mt["seat_force_z_min_ok"] = mt["seat_force_z_min"]
    torques = {j: float(np.max(np.abs(w(f"joint.{j}.torque")))) for j in JOINT_NAMES[1:]}
    mt["torque_max_joint"] = max(torques, key=torques.get)
    mt["torque_max"] = torques[mt["torque_max_joint"]]
    mt["hip_knee_torque_max"] = max(v for j, v in torques.items() if j.startswith(("hip", "knee")))
    mt["contact_violation_max"] = float(np.max(w("diagnostics.contactViolation"))) \
        if "diagnostics.contactViolation" in cols else 0.0
    mt["ik_conditioning_min"] = float(np.min(cols["diagnostics.ikConditioning"])) \
        if "diagnostics.ikConditioning" in cols else float("nan")

    events = {
        "event_count": int(round(cols["brake.eventCount"][-1])),
        "ik_jumps": int(round(cols["diagnostics.ikJumps"][-1])),
        "ik_artefacts": int(round(cols["diagnostics.ikArtefacts"][-1]))
        if "diagnostics.ikArtefacts" in cols else 0,
        "rope_slack_any": bool(np.any(cols["diagnostics.ropeSlack"] > 0.5)),
        "seat_lift_any": bool(np.any(cols["diagnostics.seatLift"] > 0.5))
        if "diagnostics.seatLift" in cols else False,
        "task_residual_max": float(np.max(cols["diagnostics.taskResidual"])),
        "warnings": int(n_warnings),
    }
    limits = None
    if params is not None and int(round(params["contact.model"])) == 1:
        limits = {"active_slack": ACTIVE_SLACK, "limits": {}}
        for name, slack in contact_limit_slacks(w, params).items():
            limits["limits"][name] = {
                "active_share": mean((slack <= ACTIVE_SLACK).astype(float)),
                "largest_excess": float(max(0.0, -np.min(slack))),
                "smallest_slack": float(np.min(slack))}
    win = {"cycle_period": T, "cycles": n_cycles, "t_start": t_start, "t_end": t_end,
           "t_first_sample": float(tw[0]), "samples": int(m.sum()), "window_request": window,
           "definition": __doc__.split("Analysis window")[1].strip()}
    notes = []
    wanted = max(1, math.floor(window / T + 1e-9))
    if n_cycles < wanted:
        notes.append(
            f"warning: the run ({t_end - float(t[0]):g} s) is too short for steady cycles: "
            f"the summary covers {n_cycles:g} cycle(s) from t = {t_start:.2f} s instead of "
            f"{wanted} cycle(s) in the last {window:g} s; run at least {2 * window:g} s "
            f"(e.g. --duration 10)")
    return {"window": win, "metrics": mt, "events": events, "warnings": warning_list,
            "default_scenario": bool(default_scenario), "notes": notes,
            "joint_work": joint_work, "contact_limits": limits}


def targets_json(summary=None):
    """The targets as JSON (with the run's judgement when `summary` is given)."""
    out = {}
    for k, t in TARGETS.items():
        def finite(v):  # JSON has no infinity: an open bound is null
            return None if v is not None and math.isinf(v) else v

        d = {"label": t.label.strip(), "unit": t.unit, "lo": t.lo, "hi": finite(t.hi),
             "kind": t.kind, "source": t.source}
        if summary is not None:
            lo, hi = t.range_for(summary["metrics"])
            d.update(lo=lo, hi=finite(hi), status=status(t, summary))
        out[k] = d
    return out


def status(t: Target, summary) -> str:
    """"ok", "OUTSIDE", "n/a" (a scenario check outside the default scenario), "ref" (a
    literature value outside the default scenario: for reference) or "" (not judged)."""
    lo, hi = t.range_for(summary["metrics"])
    if lo is None or t.kind == "info":
        return ""
    if not t.judged_in(summary.get("default_scenario", True)):
        return "ref" if t.kind == "literature" else "n/a"
    v = summary["metrics"][_key_of(t)]
    # a point target within 2 %; a range up to rounding (a bound that the model holds exactly,
    # such as the strap limit, must not read OUTSIDE by 1e-13)
    finite = [abs(x) for x in (lo, hi) if not math.isinf(x)]
    tol = (0.02 * max(abs(lo), abs(hi), 1e-12) if lo == hi and lo != 0
           else 1e-9 * max(finite + [1.0]))
    return "ok" if lo - tol <= v <= hi + tol else "OUTSIDE"


def _key_of(t: Target) -> str:
    for k, v in TARGETS.items():
        if v is t:
            return k
    raise KeyError(t.label)


def _fmt(v):
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (int, np.integer)):
        return str(v)
    a = abs(v)
    if a != 0 and (a < 0.01 or a >= 1e5):
        return f"{v:.3e}"
    return f"{v:.3f}" if a < 10 else f"{v:.1f}"


def table(summary) -> str:
    """The printable summary table (metric, value, unit, target, kind, status, source),
    then the events, the FMU's warnings (deduplicated) and the notes."""
    mt, ev, win = summary["metrics"], summary["events"], summary["window"]
    default = summary.get("default_scenario", True)
    lines = [f"Summary over the last {win['cycles']:g} whole cycle(s): "
             f"t = {win['t_start']:.3f} .. {win['t_end']:.3f} s (T = {win['cycle_period']:.4f} s)"
             + ("" if default else "; not the default scenario: its scenario checks are n/a, "
               "the literature values for reference (ref)")]
    head = (f"{'metric':34s} {'value':>10s} {'unit':6s} {'target':>12s}  {'kind':12s} "
            f"{'status':7s} source")
    lines += [head, "-" * len(head)]
    for key, t in TARGETS.items():
        v = mt[key]
        lo, hi = t.range_for(mt)
        if lo is None:
            tgt = ""
        else:
            tgt = (f"{_fmt(lo)}" if lo == hi else f">= {_fmt(lo)}" if hi == math.inf
                   else f"{_fmt(lo)}..{_fmt(hi)}")
        kind = "" if t.kind == "info" else t.kind
        source = t.source
        if key == "torque_max" and "torque_max_joint" in mt:
            source = f"{mt['torque_max_joint']}; {source}"
        lines.append(f"{t.label:34s} {_fmt(v):>10s} {t.unit:6s} {tgt:>12s}  {kind:12s} "
                     f"{status(t, summary):7s} {source}")
    lines.append(f"events (whole run): brake events {ev['event_count']}, IK jumps {ev['ik_jumps']}, "
                 f"artefacts {ev.get('ik_artefacts', 0)}"
        f", rope slack {_fmt(ev['rope_slack_any'])}, seat lift {_fmt(ev['seat_lift_any'])}"
        f", max task residual {ev['task_residual_max']:.2e} m, FMU warnings {ev['warnings']}")
    lim = summary.get("contact_limits")
    if lim:
        lines.append("contact limits active (share of the window; largest excess): " + ", ".join(
            f"{k.replace('_', ' ')} {100 * v['active_share']:.0f} %"
            + (f" (beyond it by up to {v['largest_excess']:.3g})"
               if v["largest_excess"] > ACTIVE_SLACK else "")
            for k, v in lim["limits"].items()))
    jw = summary.get("joint_work")
    if jw:
        lines.append("joint work per cycle, positive / negative: " + ", ".join(
            f"{g} {v['positive']:.1f} / {v['negative']:.1f} J" for g, v in jw["groups"].items()))
        top = sorted(jw["joints"].items(), key=lambda kv: -kv[1]["positive"])[:5]
        lines.append("  largest positive work: " + ", ".join(
            f"{j} {v['positive']:.1f} J" for j, v in top))
    for w in summary.get("warnings", []):
        when = f", first at t = {w['first_time']:.3f} s" if w.get("first_time") is not None else ""
        lines.append(f"  FMU warning x{w['count']}{when}: {w['message']}")
    lines += summary.get("notes", [])
    return "\n".join(lines)


# ----------------------------------------------------------------------------- figure

RIGHT, LEFT = "tab:red", "tab:blue"
MODE_COLORS = {1: ("#f4b6b6", "right drives"), 2: ("#b6c8f4", "left drives"),
               3: ("#cccccc", "shaft stopped")}


def _shade_modes(ax, t, mode):
    mode = np.round(mode).astype(int)
    edges = np.flatnonzero(np.diff(mode)) + 1
    starts = np.r_[0, edges]
    ends = np.r_[edges, len(mode) - 1]
    for s, e in zip(starts, ends):
        if mode[s] in MODE_COLORS:
            ax.axvspan(t[s], t[e], color=MODE_COLORS[mode[s]][0], lw=0, alpha=0.6)


def run_title(sets: dict, paper: bool = False) -> str:
    """The figure title of a run: the default scenario, or the parameters set; `paper`: the
    paper's configuration (equal-weight criterion, pseudo-inverse contacts)."""
    config = ", paper's configuration" if paper else ""
    if not sets:
        return "KayakErgometer, default scenario" + config
    parts = [config.lstrip(", ")] if paper else []
    for k, v in sets.items():
        if k == "task.strokeRate":
            parts.append(f"{v:g} strokes/min")
        else:
            parts.append(f"{k} = {v:g}" if isinstance(v, (int, float)) and not isinstance(v, bool)
                         else f"{k} = {str(v).lower()}")
    return "KayakErgometer, " + ", ".join(parts)


def _work_panel(ax, jw):
    """Positive and negative work per cycle of every joint (summary's joint_work), bars."""
    if not jw:
        ax.set_axis_off()
        return
    names = list(jw["joints"])
    x = np.arange(len(names))
    ax.bar(x, [jw["joints"][n]["positive"] for n in names], color="tab:orange", label="positive")
    ax.bar(x, [jw["joints"][n]["negative"] for n in names], color="tab:blue", label="negative")
    ax.set_xticks(x, names, rotation=90, fontsize=6)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_ylabel("work per cycle [J]")
    g = jw["groups"]
    ax.set_title("Joint work per cycle; positive / negative: " + ", ".join(
        f"{k} {v['positive']:.0f} / {v['negative']:.0f} J" for k, v in g.items()), fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3, axis="y")


def _limits_panel(ax, lim):
    """Share of the window each contact limit is active (summary's contact_limits), bars."""
    if not lim:
        ax.text(0.5, 0.5, "contact limits: none (contact.model = 0)", ha="center",
                va="center", transform=ax.transAxes)
        ax.set_axis_off()
        return
    names = list(lim["limits"])
    y = np.arange(len(names))
    ax.barh(y, [100.0 * lim["limits"][n]["active_share"] for n in names], color="0.4")
    ax.set_yticks(y, [n.replace("_", " ") for n in names], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlim(0.0, 100.0)
    ax.set_xlabel("share of the window the limit is active [%]")
    ax.set_title("Contact limits: where the contacts, not the motion, set the forces",
                 fontsize=9)
    ax.grid(alpha=0.3, axis="x")


def figure(cols, summary, path, title="KayakErgometer, default scenario", diff=None):
    """The multi-panel figure of the analysis window, saved to `path` (PNG). With `diff` (a
    dict of columns: time, trolley.position, force.ropeRight.tension,
    force.ropeLeft.tension, each split minus monolith) one more panel, across the page,
    shows that difference over the whole run."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    win = summary["window"]
    m = cols["time"] >= win["t_start"] - 1e-9
    t = cols["time"][m]

    def c(n):
        return cols[n][m]

    # 8 time panels (4 rows), the summary's joint work and contact limits (a row), and the
    # split-minus-monolith difference across the page (a row, with `diff`)
    rows = 5 + (diff is not None)
    fig = plt.figure(figsize=(14, 17.5 + 3.0 * (diff is not None)))
    grid = fig.add_gridspec(rows, 2)
    axs = [fig.add_subplot(grid[i // 2, i % 2]) for i in range(8)]
    for ax in axs[:6]:
        ax.sharex(axs[7])

    ax = axs[0]
    ax.plot(t, c("trolley.position"), "k")
    ax.set_ylabel("trolley position q26 [m]")
    ax2 = ax.twinx()
    ax2.plot(t, c("force.bungee"), color="tab:green", lw=0.8)
    ax2.set_ylabel("bungee force [N]", color="tab:green")
    ax.set_title("Trolley position (black) and bungee force (green)")

    ax = axs[1]
    ax.plot(t, c("trolley.velocity"), "k")
    ax.set_ylabel("trolley velocity [m/s]")
    ax2 = ax.twinx()
    ax2.plot(t, c("trolley.acceleration"), color="tab:purple", lw=0.8)
    ax2.set_ylabel("trolley acceleration [m/s²]", color="tab:purple")
    ax.set_title("Trolley velocity (black) and acceleration (purple)")

    ax = axs[2]
    _shade_modes(ax, t, c("brake.mode"))
    ax.plot(t, c("force.ropeRight.tension"), color=RIGHT, label="right rope")
    ax.plot(t, c("force.ropeLeft.tension"), color=LEFT, label="left rope")
    ax.set_ylabel("rope tension [N]")
    handles = ax.get_legend_handles_labels()[0] + [
        Patch(color=col, alpha=0.6, label=lab) for col, lab in MODE_COLORS.values()]
    ax.legend(handles=handles, loc="upper right", fontsize=8, ncol=2)
    ax.set_title("Rope tensions, brake mode shaded (white: free)")

    ax = axs[3]
    _shade_modes(ax, t, c("brake.mode"))
    ax.plot(t, c("brake.shaft.speed"), "k", lw=2, label="shaft ω")
    ax.plot(t, c("brake.pulleyRight.speed"), color=RIGHT, lw=1, label="right pulley")
    ax.plot(t, c("brake.pulleyLeft.speed"), color=LEFT, lw=1, label="left pulley")
    ax.set_ylabel("angular speed [rad/s]")
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("Shaft and pulley speeds")

    ax = axs[4]
    ax.plot(t, c("force.seat.z"), "k", label="seat z")
    ax.plot(t, c("force.seat.x"), "k--", label="seat x")
    ax.plot(t, c("force.footRight.x"), color=RIGHT, label="right foot x")
    ax.plot(t, c("force.footLeft.x"), color=LEFT, label="left foot x")
    ax.plot(t, c("force.footRight.z"), color=RIGHT, ls=":", label="right foot z")
    ax.plot(t, c("force.footLeft.z"), color=LEFT, ls=":", label="left foot z")
    ax.set_ylabel("force on the paddler [N]")
    ax.legend(loc="upper right", fontsize=8, ncol=3)
    ax.set_title("Seat and footrest forces (on the paddler, W frame)")

    ax = axs[5]
    for n, col, ls in [("shoulderFlexionRight", RIGHT, "-"), ("shoulderFlexionLeft", LEFT, "-"),
                       ("elbowFlexionRight", RIGHT, "--"), ("elbowFlexionLeft", LEFT, "--")]:
        ax.plot(t, c(f"joint.{n}.torque"), color=col, ls=ls, label=n)
    ax.set_ylabel("joint torque [N·m]")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.set_title("Arm torques: shoulder flexion (solid), elbow flexion (dashed)")

    ax = axs[6]
    for n, col, ls in [("thoraxFlexion", "k", "-"), ("thoraxRotation", "tab:green", "-"),
                       ("hipFlexionRight", RIGHT, "-"), ("hipFlexionLeft", LEFT, "-"),
                       ("kneeFlexionRight", RIGHT, "--"), ("kneeFlexionLeft", LEFT, "--")]:
        ax.plot(t, c(f"joint.{n}.torque"), color=col, ls=ls, label=n)
    ax.set_ylabel("joint torque [N·m]")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.set_title("Trunk and leg torques: hip (solid), knee (dashed)")

    ax = axs[7]
    ax.plot(t, c("power.ropeRight"), color=RIGHT, label="right rope")
    ax.plot(t, c("power.ropeLeft"), color=LEFT, label="left rope")
    ax.plot(t, c("power.brake"), "k", label="brake (dissipated)")
    ax.plot(t, c("power.joints"), color="tab:orange", lw=0.8, label="joints")
    ax.set_ylabel("power [W]")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.set_title("Powers")

    for ax in axs[6:]:
        ax.set_xlabel("time [s]")
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.set_xlim(t[0], t[-1])
    _work_panel(fig.add_subplot(grid[4, 0]), summary.get("joint_work"))
    _limits_panel(fig.add_subplot(grid[4, 1]), summary.get("contact_limits"))
    if diff is not None:
        ax = fig.add_subplot(grid[5, :])
        td = diff["time"]
        ax.plot(td, 1e3 * diff["trolley.position"], "k", label="trolley position [mm]")
        ax.set_ylabel("trolley position difference [mm]")
        ax.set_xlabel("time [s] (whole run)")
        ax2 = ax.twinx()
        ax2.plot(td, diff["force.ropeRight.tension"], color=RIGHT, lw=0.7, label="right rope")
        ax2.plot(td, diff["force.ropeLeft.tension"], color=LEFT, lw=0.7, label="left rope")
        ax2.set_ylabel("rope tension difference [N]")
        ax2.legend(loc="upper right", fontsize=8)
        ax.set_title("Split (KayakPaddler + AirBrakeErgometer, libcosim) minus monolith: "
                     "trolley position (black) and rope tensions")
        ax.grid(alpha=0.3)
        ax.set_xlim(td[0], td[-1])
    mt = summary["metrics"]
    fig.suptitle(
        f"{title}: last {win['cycles']:g} cycle(s), {mt['stroke_rate']:g} strokes/min — "
        f"mean rope power {mt['mean_rope_power']:.0f} W, peak rope force "
        f"{max(mt['peak_rope_force_right'], mt['peak_rope_force_left']):.0f} N, "
        f"surge {100 * mt['trolley_surge_range']:.1f} cm", fontsize=12)
    # a fixed layout: tight_layout measured every tick label of the 24 axes again, about 40 %
    # of the figure's time
    fig.subplots_adjust(left=0.06, right=0.94, bottom=0.075, top=0.955, hspace=0.4, wspace=0.3)
    fig.savefig(path, dpi=90)
    plt.close(fig)
