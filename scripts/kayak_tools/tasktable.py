"""Periodic cubic splines of the cycle phase, and the task-table file of the FMU's Table task
source (`task.source = 2`, `task.file`), mirroring src/inverse_kinematics/task_table.rs.

A periodic cubic spline with knots k_0 < ... < k_{n-1} in [0, 1) (period 1, k_n = k_0 + 1)
and knot values y_i is, on [k_i, k_{i+1}] with h_i = k_{i+1} - k_i and s = u - k_i,
    S(u) = y_i + b_i s + c_i s^2 + d_i s^3,
    c_i = M_i / 2,  d_i = (M_{i+1} - M_i) / (6 h_i),  b_i = (y_{i+1} - y_i)/h_i - h_i (2 M_i + M_{i+1})/6,
with the knot curvatures M solving the cyclic tridiagonal system
    h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 ((y_{i+1} - y_i)/h_i - (y_i - y_{i-1})/h_{i-1}).
S, S' and S'' are continuous at every knot (C^2). S is linear in y, which makes a least-squares
fit of the knot values a linear problem (`basis`).

The table file: '#' comment lines, a header `phase,task.paddle.x,...`, rows of the phase
u in [0, 1] (strictly increasing from 0, the last row at 1 repeating the first) and the seven
values. The FMU builds the periodic spline through the rows, so a spline written at its own
knots (plus u = 0, where the spline is a plain cubic) is reproduced exactly.
"""
from __future__ import annotations

import numpy as np

TASK_NAMES = [
    "task.paddle.x",
    "task.paddle.y",
    "task.paddle.z",
    "task.paddle.azimuth",
    "task.paddle.elevation",
    "task.pelvis.rotation",
    "task.thorax.rotation",
]


class PeriodicSpline:
    """Periodic (period 1) cubic spline of one or more signals.

    knots: (n,) increasing in [0, 1), n >= 3; values: (n,) or (n, m)."""

    def __init__(self, knots, values):
        k = np.asarray(knots, float)
        y = np.asarray(values, float)
        self.squeeze = y.ndim == 1
        y = y.reshape(len(k), -1)
        n = len(k)
        if n < 3 or not np.all(np.diff(k) > 0) or k[0] < 0 or k[-1] >= 1:
            raise ValueError("a periodic spline needs >= 3 increasing knots in [0, 1)")
        h = np.diff(np.append(k, k[0] + 1.0))
        ip = (np.arange(n) + 1) % n
        im = (np.arange(n) - 1) % n
        a = np.zeros((n, n))
        for i in range(n):
            a[i, im[i]] += h[im[i]]
            a[i, i] += 2.0 * (h[im[i]] + h[i])
            a[i, ip[i]] += h[i]
        r = 6.0 * ((y[ip] - y) / h[:, None] - (y - y[im]) / h[im][:, None])
        m = np.linalg.solve(a, r)
        self.knots = k
        self.h = h
        # pieces[i] = [a, b, c, d] per signal: (n, 4, m)
        self.pieces = np.stack([
            y,
            (y[ip] - y) / h[:, None] - h[:, None] * (2.0 * m + m[ip]) / 6.0,
            0.5 * m,
            (m[ip] - m) / (6.0 * h[:, None]),
        ], axis=1)

    def _locate(self, u):
        w = np.mod(np.asarray(u, float), 1.0)
        w = np.where(w < self.knots[0], w + 1.0, w)
        i = np.clip(np.searchsorted(self.knots, w, side="right") - 1, 0, len(self.knots) - 1)
        return i, w - self.knots[i]

    def piece(self, i, s, der=0):
        """Derivative `der` (0..3) of piece i at local coordinate s (used as is, also past the
        piece's end): shape (len(s), m)."""
        p = self.pieces[np.asarray(i)]
        s = np.asarray(s, float)[..., None]
        a, b, c, d = p[..., 0, :], p[..., 1, :], p[..., 2, :], p[..., 3, :]
        if der == 0:
            return a + s * (b + s * (c + s * d))
        if der == 1:
            return b + s * (2.0 * c + 3.0 * s * d)
        if der == 2:
            return 2.0 * c + 6.0 * s * d
        return 6.0 * d + 0.0 * s

    def __call__(self, u, der=0):
        """Value (der=0) or phase derivative (1, 2) at phases u (any real)."""
        i, s = self._locate(u)
        out = self.piece(i, s, der)
        return out[:, 0] if self.squeeze else out

    def jumps(self):
        """For each knot i, the jump right - left of S, S', S'' (left: piece i-1 at its end):
        shape (n, 3, m)."""
        n = len(self.knots)
        out = np.zeros((n, 3, self.pieces.shape[2]))
        for o in range(3):
            right = self.piece(np.arange(n), np.zeros(n), o)
            left = self.piece((np.arange(n) - 1) % n, self.h[(np.arange(n) - 1) % n], o)
            out[:, o, :] = right - left
        return out


def basis(knots, u):
    """Matrix B (len(u), n) with S(u) = B @ y for the periodic spline of knot values y."""
    n = len(knots)
    return PeriodicSpline(knots, np.eye(n))(u)


def table_rows(spline: PeriodicSpline):
    """The knots of the FMU table for `spline` (its knots, u = 0 added, u = 1 closing) and
    the values there: (phases, values (n + ..., 7))."""
    k = spline.knots
    phases = np.unique(np.concatenate([[0.0], k]))
    values = spline(phases)
    if values.ndim == 1:
        values = values[:, None]
    phases = np.append(phases, 1.0)
    values = np.vstack([values, values[:1]])
    return phases, values


def write_table(path, phases, values, comment=""):
    """Writes a task-table file (17 significant digits: read back exactly)."""
    with open(path, "w") as f:
        for line in comment.splitlines():
            f.write(f"# {line}\n")
        f.write(",".join(["phase"] + TASK_NAMES) + "\n")
        for u, row in zip(phases, values):
            f.write(",".join(f"{x:.17e}" for x in [u, *row]) + "\n")


def read_table(path):
    """(phases, values (n, 7) in TASK_NAMES order) of a task-table file (no validation
    beyond the header: the FMU checks the rest)."""
    rows, header = [], None
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            fields = [x.strip() for x in s.split(",")]
            if header is None:
                header = fields
                continue
            rows.append([float(x) for x in fields])
    data = np.array(rows)
    cols = [header.index(n) for n in TASK_NAMES]
    return data[:, 0], data[:, cols]
