"""Biot-Savart influence of the horseshoe vortices of a :class:`~vcwing.vlm.lattice.Lattice`.

Velocity induced by a straight segment P->Q of unit circulation at X (Katz & Plotkin
2001, Eq 10.115, in the form without the segment-length factor):

    v = (r1 x r2) (|r1| + |r2|) / (4 pi |r1| |r2| (|r1| |r2| + r1.r2)),  r1 = X-P, r2 = X-Q,

and by a semi-infinite line from P along the unit vector u (vortex pointing to infinity):

    v = (u x r) / (4 pi |r| (|r| - u.r)),  r = X - P.

Points on a segment or on its extension inside the segment (self-induction of a bound
vortex at its own midpoint) get zero.  A horseshoe of panel j is
``-SI(TE_a) - chain_a(k..TE) + bound(A->B) + chain_b(k..TE) + SI(TE_b)``; the chordwise
chains are shared by all panels of an edge, so they are computed once per elementary
edge segment and combined by cumulative sums (about 2.2 segment evaluations per panel
instead of 5).  Work is done in row chunks of about ``CHUNK`` point-panel pairs, so the
memory is O(N^2) only in the output matrices.
"""

from __future__ import annotations

import numpy as np

CHUNK = 1 << 20
_EPS = 1e-12
_FOUR_PI = 4.0 * np.pi


def _finite_segments(x, y, z, P, Q):
    """(m, K) velocity components at points (m,1 columns) from segments P->Q (K, 3)."""
    r1x, r1y, r1z = x - P[:, 0], y - P[:, 1], z - P[:, 2]
    r2x, r2y, r2z = x - Q[:, 0], y - Q[:, 1], z - Q[:, 2]
    n1 = np.sqrt(r1x * r1x + r1y * r1y + r1z * r1z)
    n2 = np.sqrt(r2x * r2x + r2y * r2y + r2z * r2z)
    n12 = n1 * n2
    den = r1x * r2x
    den += r1y * r2y
    den += r1z * r2z
    den += n12
    # den = |r1||r2| + r1.r2 -> 0 on the segment; |r1||r2| -> 0 at its ends
    bad = den <= _EPS * (n12 + _EPS)
    den *= n12
    n1 += n2
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.divide(n1, den, out=np.zeros_like(den), where=~bad)
    f *= 1.0 / _FOUR_PI
    vx = r1y * r2z
    vx -= r1z * r2y
    vx *= f
    vy = r1z * r2x
    vy -= r1x * r2z
    vy *= f
    vz = r1x * r2y
    vz -= r1y * r2x
    vz *= f
    return vx, vy, vz


def _semi_infinite(x, y, z, P, u):
    """(m, K) velocity components from semi-infinite lines starting at P (K, 3) along u."""
    rx, ry, rz = x - P[:, 0], y - P[:, 1], z - P[:, 2]
    nr = np.sqrt(rx * rx + ry * ry + rz * rz)
    ur = u[0] * rx + u[1] * ry + u[2] * rz
    den = nr * (nr - ur)
    bad = den <= _EPS * (nr * nr + _EPS)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.divide(1.0 / _FOUR_PI, den, out=np.zeros_like(den), where=~bad)
    vx = (u[1] * rz - u[2] * ry) * f
    vy = (u[2] * rx - u[0] * rz) * f
    vz = (u[0] * ry - u[1] * rx) * f
    return vx, vy, vz


class _Plan:
    """Index bookkeeping shared by all blocks of one lattice."""

    def __init__(self, lat, u, xscale):
        s = np.array([xscale, 1.0, 1.0])
        self.A, self.B = lat.A * s, lat.B * s
        self.P, self.Q = lat.seg_P * s, lat.seg_Q * s
        self.inf_cols = np.unique(np.concatenate([lat.start_a, lat.start_b]))
        fin = np.ones(len(lat.seg_P), bool)
        fin[self.inf_cols] = False
        self.fin_cols = np.flatnonzero(fin)
        self.Pinf = self.P[self.inf_cols]
        uu = np.asarray(u, float) * s
        self.u = uu / np.linalg.norm(uu)
        # cumulative-sum gathers: chain(e,k) + SI(e) = cs[pos + 1] - cs[start]
        self.ib1, self.sb = lat.ib + 1, lat.start_b
        self.ia1, self.sa = lat.ia + 1, lat.start_a
        self.n_seg = len(lat.seg_P)
        self.n = len(lat.A)
        self.s = s


def blocks(lat, points, u, *, xscale=1.0, chunk=CHUNK):
    """Yield ``(rows, vx, vy, vz)``: velocity at ``points[rows]`` per unit circulation of
    every horseshoe, arrays (m, N).  ``u``: wake direction (unit, free stream); ``xscale``
    stretches x (Prandtl-Glauert, 1/beta)."""
    plan = _Plan(lat, u, xscale)
    pts = np.asarray(points, float) * plan.s
    m = max(1, chunk // (plan.n_seg + plan.n))
    for r0 in range(0, len(pts), m):
        rows = slice(r0, min(r0 + m, len(pts)))
        x = pts[rows, 0:1]
        y = pts[rows, 1:2]
        z = pts[rows, 2:3]
        vals = []
        fx, fy, fz = _finite_segments(x, y, z, plan.P[plan.fin_cols], plan.Q[plan.fin_cols])
        ix, iy, iz = _semi_infinite(x, y, z, plan.Pinf, plan.u)
        bx, by, bz = _finite_segments(x, y, z, plan.A, plan.B)
        for f, i, b in ((fx, ix, bx), (fy, iy, by), (fz, iz, bz)):
            full = np.zeros((f.shape[0], plan.n_seg + 1))
            full[:, 1 + plan.fin_cols] = f
            full[:, 1 + plan.inf_cols] = i
            np.cumsum(full, axis=1, out=full)
            b += full[:, plan.ib1]
            b -= full[:, plan.sb]
            b -= full[:, plan.ia1]
            b += full[:, plan.sa]
            vals.append(b)
        yield rows, vals[0], vals[1], vals[2]


def normal_wash(lat, points, directions, u, *, xscale=1.0, chunk=CHUNK):
    """Matrices ``D_k[i, j] = v_j(points_i) . directions_k[i]`` for each (N_pts, 3) array
    in ``directions`` (e.g. the normals -> the influence matrix; the chordwise tangents)."""
    out = [np.empty((len(points), lat.n_panels)) for _ in directions]
    for rows, vx, vy, vz in blocks(lat, points, u, xscale=xscale, chunk=chunk):
        for o, d in zip(out, directions, strict=True):
            dd = d[rows]
            o[rows] = vx * dd[:, 0:1] + vy * dd[:, 1:2] + vz * dd[:, 2:3]
    return out


def induced(lat, points, G, u, *, xscale=1.0, chunk=CHUNK):
    """Induced velocities (3, N_pts, ncol) at ``points`` for circulation columns ``G``
    (N, ncol)."""
    G = np.asarray(G, float)
    if G.ndim == 1:
        G = G[:, None]
    out = np.empty((3, len(points), G.shape[1]))
    for rows, vx, vy, vz in blocks(lat, points, u, xscale=xscale, chunk=chunk):
        out[0, rows] = vx @ G
        out[1, rows] = vy @ G
        out[2, rows] = vz @ G
    return out


def wake_rotation(lat, points, gamma, u, du, *, xscale=1.0, chunk=CHUNK):
    """Velocity change (N_pts, 3) at ``points`` when the semi-infinite trailing legs of
    circulation ``gamma`` turn by ``du`` (perpendicular to the unit ``u``): the exact
    derivative of the free-stream-aligned wake's influence,

        d v = [(du x r) / D + (u x r) |r| (du . r) / D^2] / (4 pi),  D = |r| (|r| - u.r),

    summed over the trailing-edge nodes with their net leg strengths."""
    plan = _Plan(lat, u, xscale)
    s = plan.s
    uu, dd = np.asarray(u, float) * s, np.asarray(du, float) * s
    nu = np.linalg.norm(uu)
    u1 = uu / nu
    du1 = dd / nu - u1 * (u1 @ dd) / nu  # derivative of the normalized stretched direction
    sig = (np.bincount(lat.start_b, weights=gamma, minlength=plan.n_seg)
           - np.bincount(lat.start_a, weights=gamma, minlength=plan.n_seg))[plan.inf_cols]
    P = plan.Pinf
    pts = np.asarray(points, float) * s
    out = np.empty((len(pts), 3))
    m = max(1, chunk // max(1, len(P)))
    for r0 in range(0, len(pts), m):
        rows = slice(r0, min(r0 + m, len(pts)))
        r = pts[rows, None, :] - P[None, :, :]
        nr = np.linalg.norm(r, axis=-1)
        ur = r @ u1
        D = nr * (nr - ur)
        ok = D > _EPS * (nr * nr + _EPS)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = np.where(ok, 1.0 / D, 0.0)
        dur = r @ du1
        term = (np.cross(du1, r) * inv[..., None]
                + np.cross(u1, r) * (nr * dur * inv * inv)[..., None])
        out[rows] = np.einsum("e,mec->mc", sig, term) / _FOUR_PI
    return out
