"""Benchmark of the vortex-lattice solver (vcwing.vlm).

Measures, in one run:

1. the Citation V (whole aircraft) at the default lattice and refined wing lattices up
   to N >= 4000 panels: build + solve time, full derivative-set time (9 inputs, one LU)
   and their ratio (target <= 1.3);
2. the same wing alone, side by side with AeroSandbox's ``VortexLatticeMethod`` on an
   identical lattice (same partitions, panel counts, linear spacing, wake along the
   free stream): solve-time ratio (target >= 6x at N ~ 4000) and CL of both;
3. optionally (``--big``) the N = 8000 wing alone and the Citation V at N ~ 7800 (every
   input): solve and derivative set with their peak resident memory (target: fits in
   4 GB thanks to the chunked influence assembly);
4. where the CL and Cm of the two codes part, on the wing alone at 8 x 8 panels a
   partition, alpha = 2 deg and the state's alpha: trailing legs along body x in both
   codes (``wake=(1, 0, 0)``, ``align_trailing_vortices_with_wind=False``) for the
   planar flat wing, the dihedral alone, the twist alone and both, then legs along the
   free stream for the planar flat wing and the real one.

AeroSandbox is installed for this benchmark only (``pip install aerosandbox``); it is
not a dependency of vcwing.  BLAS is pinned to one thread for both codes
(``OPENBLAS_NUM_THREADS=1``): the benchmark machine is shared and two-core, and
multi-threaded OpenBLAS is slower there.

Usage (from the repository root; ``--quick``: small sizes only, ~10 s; the full run
with ``--big`` takes about 4 min)::

    .venv/bin/pip install aerosandbox          # benchmark only
    .venv/bin/python benchmarks/vlm.py [--quick] [--big]

Results (2026-12-13, 01:54-02:03 UTC, shared 2-core machine, load average 0.9-1.0 from
other jobs for the table, 0.9-2.6 for the ``--big`` rows; single timings still scatter by
+-20 %; two consecutive runs, times in s):

==============================  ===========  ===========  =================
Citation V, N panels            solve        derivatives  ratio (<= 1.3)
==============================  ===========  ===========  =================
658 (default lattice)           0.10 / 0.10  0.12 / 0.12  1.18 / 1.19
1078                            0.22 / 0.22  0.26 / 0.25  1.18 / 1.15
3598                            2.60 / 2.07  2.55 / 2.42  0.98 / 1.16
6538                            8.03 / 7.50  9.09 / 9.30  1.13 / 1.24
7798 (``--big``, every input)   12.0 / 10.9  14.5 / 13.1  1.21 / 1.20
8000 wing alone (``--big``)     13.7 / 12.2  12.8 / 15.2  0.94 / 1.25
==============================  ===========  ===========  =================

(``--big``: best of the solves before and after the derivative set.)  Peak resident
memory: 0.63 GB (solve, N = 8000), 0.64 GB (derivative set, wing alone, N = 8000), 1.05 GB
(derivative set, Citation V, N = 7798, with the tangent rows of the control and
variable-camber panels): target < 4 GB met.  Before the single-pass assembly (commit
bbc3c0a) the same N = 8000 case took 24.4 / 18.2 s (solve) and 37.0 / 29.9 s (derivative
set; ratio 1.52 / 1.64) with peaks of 1.08 / 1.56 GB.  Profiling (cProfile) showed that
the per-input work was never the cost (the extra right-hand sides share one LU and one
stacked ``induced_at_bound`` pass; ``wake_rotation`` is 0.35 s at N = 8000): the excess
was memory traffic, the two full n0/x projection matrices kept for the tangents
(2 x N^2/2 doubles) and the N^2 copy LAPACK made of the C-ordered influence matrix.  Now
``A`` and the tangent rows are written chunk by chunk in the kernel pass, only rows whose
normals turn with an input keep ONE projection each (``T g`` follows exactly from
``A g``), and ``A^T`` (Fortran-ordered) is factored in place.  Wing alone against
AeroSandbox 4.2.10 ``VortexLatticeMethod`` on identical lattices: speed-up 2.2 / 1.8 at
N = 400, 2.0 / 1.8 at N = 1000, 12.4 / 10.5 at N = 4000 (target >= 6 at N ~ 4000: met);
CL 0.9944 (ours) against 1.0119 (AeroSandbox) at N = 4000, a 1.8 % difference that
item 4 explains (2026-12-13, N = 640, ours / ASB - 1 at alpha = 2 / 10.39 deg).  With the
legs along body x, the planar, flat, untwisted wing agrees to round-off (CL -2.4e-13 /
-2.4e-13, Cm -1.9e-12 / -3.6e-12: both codes build the same horseshoes, bound vortex at
the panel quarter chord, legs along x), and so does the wing with its dihedral alone.
Twist parts them: CL -0.59 / -0.39 % alone, +0.59 / +0.72 % with the dihedral (Cm
within 5.1e-4), because AeroSandbox rotates the sections about their leading edges (a
warped surface whose normals lean spanwise, by up to 2.1 deg) where vcwing rotates the
normals of the planar lattice (small-angle incidence, as Tornado's camber and AVL); the
normals' x components agree within 0.003 deg (lean and x components: a side check of the
two lattices, not printed).  With the legs along the free stream the
leg model adds the rest, growing with alpha: CL -0.24 / -1.79 % on the planar flat wing,
-0.69 / -1.92 % on the real one (Cm within 7.3e-4 / 3.4e-3): AeroSandbox's legs leave the
bound vortex straight along the wind, vcwing's (Tornado's 7-segment horseshoe) run along
the panel to the trailing edge and only then along the free stream.  The derivative-set
ratio is within 1.3 at every size in both runs; the remaining scatter (0.9-1.25 for the
wing alone, whose derivative set adds < 1 s of work to a 12 s solve) is the machine load.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import math  # noqa: E402
import resource  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

import vcwing  # noqa: E402
from vcwing import vlm  # noqa: E402
from vcwing.geometry import Aircraft  # noqa: E402

STATE = vlm.FlightState(alpha=math.radians(10.39), V=58.0, h=1000.0,
                        delta_e=math.radians(-10.48))
WING_STATE = STATE.with_(delta_e=0.0)


def best(f, repeat):
    t = []
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        t.append(time.perf_counter() - t0)
    return min(t), out


def best_pair(f, g, repeat):
    """Best-of-``repeat`` times of f and g measured alternately (the machine is shared:
    interleaving exposes both to the same load)."""
    tf, tg, out = [], [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        tf.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        g()
        tg.append(time.perf_counter() - t0)
    return min(tf), min(tg), out


def citation_rows(factors, repeat):
    print("Citation V (whole aircraft), wing lattice refined; times in s")
    print(f"{'N':>6} {'solve':>8} {'derivs':>8} {'ratio':>6}  CL      Cm")
    for sf, cf in factors:
        ac = vcwing.citation_v(span_factor=sf, chord_factor=cf)

        def one(ac=ac):
            return vlm.solve(ac, STATE)

        def full(ac=ac):
            return vlm.derivatives(ac, STATE)

        ts, td, s = best_pair(one, full, repeat)
        n = s.lattice.n_panels
        print(f"{n:6d} {ts:8.3f} {td:8.3f} {td / ts:6.2f}  {s.CL:.4f}  {s.Cm:.4f}")


def uniform_wing(k: int, m: int) -> Aircraft:
    """The Citation V wing alone (flat, untwisted mean line kept as incidence), every
    partition with k spanwise and m chordwise linearly spaced panels."""
    ac = vcwing.citation_v(fuselage=False, engine=False, tails=False, camber=False)
    w = ac.surface("wing")
    parts = tuple(replace(p, n_span=k, n_chord=m, controls=()) for p in w.partitions)
    return replace(ac, surfaces=(replace(w, partitions=parts),), variable_camber=None)


def asb_wing(ac: Aircraft):
    import aerosandbox as asb

    w = ac.surface("wing")
    st = w.stations()
    inc = [w.partitions[0].incidence[0]] + [p.incidence[1] for p in w.partitions]
    xsecs = [asb.WingXSec(xyz_le=list(map(float, st["le"][i])), chord=float(st["chord"][i]),
                          twist=math.degrees(inc[i]), airfoil=asb.Airfoil("naca0012"))
             for i in range(len(st["chord"]))]
    wing = asb.Wing(name="wing", symmetric=True, xsecs=xsecs)
    return asb.Airplane(wings=[wing], xyz_ref=list(ac.cg), s_ref=ac.S, c_ref=ac.c,
                        b_ref=ac.b)


def versus_aerosandbox(sizes, repeat):
    try:
        import aerosandbox as asb
    except ImportError:
        print("AeroSandbox not installed: skipping the comparison (pip install aerosandbox)")
        return
    print("\nCitation V wing alone, identical lattices: vcwing.vlm vs AeroSandbox "
          f"{asb.__version__} VortexLatticeMethod (s)")
    print(f"{'N':>6} {'vcwing':>8} {'ASB':>8} {'speedup':>8} {'derivs':>8}  CL ours  CL ASB")
    for k, m in sizes:
        ac = uniform_wing(k, m)
        ts, td, s = best_pair(lambda ac=ac: vlm.solve(ac, WING_STATE),
                              lambda ac=ac: vlm.derivatives(ac, WING_STATE), repeat)
        plane = asb_wing(ac)
        op = asb.OperatingPoint(velocity=STATE.V, alpha=math.degrees(STATE.alpha))

        def run_asb(plane=plane, op=op, k=k, m=m):
            return asb.VortexLatticeMethod(
                airplane=plane, op_point=op, spanwise_resolution=k, chordwise_resolution=m,
                spanwise_spacing_function=np.linspace, chordwise_spacing_function=np.linspace,
                align_trailing_vortices_with_wind=True).run()

        ta, ra = best(run_asb, 1)
        print(f"{s.lattice.n_panels:6d} {ts:8.3f} {ta:8.3f} {ta / ts:8.1f} {td:8.3f}  "
              f"{s.CL:.4f}   {float(ra['CL']):.4f}")


def wing_variant(ac: Aircraft, twist: bool, dihedral: bool) -> Aircraft:
    """``ac`` with the incidence (twist) and/or the dihedral of every wing partition set
    to zero (both False: the planar, flat, untwisted wing)."""
    w = ac.surface("wing")
    parts = tuple(replace(p, incidence=p.incidence if twist else (0.0, 0.0),
                          dihedral=p.dihedral if dihedral else 0.0) for p in w.partitions)
    return replace(ac, surfaces=(replace(w, partitions=parts),))


def agreement_with_aerosandbox(k, m):
    """Where CL and Cm of the two codes part (wing alone, k x m panels a partition, legs
    along body x or along the free stream in both codes): the planar flat wing with x legs
    builds the same horseshoes (round-off); twist is applied as section rotation in
    AeroSandbox, as normal rotation here; free-stream legs leave the bound vortex along the
    wind in AeroSandbox, the trailing edge here (Tornado's 7-segment horseshoe)."""
    try:
        import aerosandbox as asb
    except ImportError:
        print("AeroSandbox not installed: skipping the agreement table")
        return
    base = uniform_wing(k, m)
    cases = (("planar flat / x-wake", wing_variant(base, False, False), False),
             ("dihedral only / x-wake", wing_variant(base, False, True), False),
             ("twist only / x-wake", wing_variant(base, True, False), False),
             ("twist+dihedral / x-wake", base, False),
             ("planar flat / free-stream wake", wing_variant(base, False, False), True),
             ("twist+dihedral / free-stream wake", base, True))
    n = vlm.build_lattice(base).n_panels
    print(f"\nAgreement with AeroSandbox, wing alone, {k} x {m} panels a partition "
          f"(N = {n}; rel. = ours / ASB - 1; dCm = ours - ASB)")
    print(f"{'alpha':>6}  {'case':<34}{'CL ours':>9}{'CL ASB':>9}{'rel.':>10}"
          f"{'Cm ours':>9}{'Cm ASB':>9}{'rel.':>10}{'dCm':>10}")
    for alpha in (math.radians(2.0), STATE.alpha):
        state = WING_STATE.with_(alpha=alpha)
        for label, ac, wind in cases:
            s = vlm.solve(ac, state, wake=None if wind else (1.0, 0.0, 0.0))
            r = asb.VortexLatticeMethod(
                airplane=asb_wing(ac),
                op_point=asb.OperatingPoint(velocity=state.V, alpha=math.degrees(alpha)),
                spanwise_resolution=k, chordwise_resolution=m,
                spanwise_spacing_function=np.linspace, chordwise_spacing_function=np.linspace,
                align_trailing_vortices_with_wind=wind).run()
            cl, cm = float(r["CL"]), float(r["Cm"])
            print(f"{math.degrees(alpha):6.2f}  {label:<34}{s.CL:9.5f}{cl:9.5f}"
                  f"{s.CL / cl - 1:10.2e}{s.Cm:9.5f}{cm:9.5f}{s.Cm / cm - 1:10.2e}"
                  f"{s.Cm - cm:10.2e}")

def big(repeat):
    """N = 8000 wing in a fresh process, so that the peak resident memory is ours."""
    import subprocess

    out = subprocess.run([sys.executable, __file__, "--big-only"], capture_output=True,
                         text=True, check=True)
    print("\n" + out.stdout.strip())


def peak_rss_gb() -> float:
    """Peak resident memory of this process [GB]: VmHWM of /proc/self/status (reset at
    exec, unlike ru_maxrss, which a child inherits from its forked parent)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return float(line.split()[1]) / 1024**2  # kB -> GB
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2


def big_only():
    """N = 8000 wing alone (memory check) and the Citation V at N ~ 7800 (every input,
    tangent rows on the control and variable-camber panels): solve, derivative set,
    solve again (the first solve of a fresh process pays the warm-up; the ratio uses the
    better solve)."""
    for label, ac, state in (("wing alone", uniform_wing(40, 20), WING_STATE),
                             ("Citation V", vcwing.citation_v(span_factor=6,
                                                              chord_factor=3), STATE)):
        ts, s = best(lambda ac=ac, state=state: vlm.solve(ac, state), 1)
        rss_s = peak_rss_gb()
        td, d = best(lambda ac=ac, state=state: vlm.derivatives(ac, state), 1)
        rss = peak_rss_gb()
        ts2, _ = best(lambda ac=ac, state=state: vlm.solve(ac, state), 1)
        n = s.lattice.n_panels
        print(f"{label}, N = {n}: solve {ts:.2f} / {ts2:.2f} s (peak resident memory "
              f"{rss_s:.2f} GB), derivative set {td:.2f} s (ratio {td / min(ts, ts2):.2f}; "
              f"peak {rss:.2f} GB; target < 4 GB)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes only")
    ap.add_argument("--big", action="store_true", help="also N = 8000 (memory check)")
    ap.add_argument("--big-only", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.big_only:
        big_only()
        return
    repeat = 1 if a.quick else 3
    factors = [(1, 1), (2, 1), (2, 2)] if a.quick else [(1, 1), (2, 1), (4, 2), (6, 2.5)]
    citation_rows(factors, repeat)
    sizes = [(4, 10), (10, 10)] if a.quick else [(4, 10), (10, 10), (20, 20)]
    versus_aerosandbox(sizes, repeat)
    agreement_with_aerosandbox(8, 8)
    if a.big:
        big(1)


if __name__ == "__main__":
    main()
