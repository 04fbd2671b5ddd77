"""Benchmark of the camber slider: time per live setting (goal <= 0.2 s, issue 6).

Run: ``.venv/bin/python benchmarks/roll.py [--repeat N] [--blas-threads N]``.  Prints the
median and worst wall time of one slider setting (one VLM solve + strip table, after the
one-off kernel cache of :mod:`vcwing.vlm_cache`) for each distribution law, and the time
of the one-off work behind the book (kernel cache, a 9-point sweep, the optimizer's
quadratic model and the SLSQP runs).  BLAS runs single-threaded unless
``--blas-threads`` says otherwise: on a shared 2-core machine a multi-threaded LU of the
742 x 742 lattice matrix is 10-20 times slower than a single-threaded one.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

if __name__ == "__main__":  # must precede the first numpy import
    _n = sys.argv[sys.argv.index("--blas-threads") + 1] if "--blas-threads" in sys.argv else "1"
    os.environ["OPENBLAS_NUM_THREADS"] = os.environ["OMP_NUM_THREADS"] = _n

import numpy as np  # noqa: E402


def _timeit(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), max(times)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=10)
    ap.add_argument("--skip-optimizer", action="store_true")
    ap.add_argument("--blas-threads", default="1", help="OPENBLAS_NUM_THREADS (default 1)")
    args = ap.parse_args(argv)

    import vcwing
    from vcwing import camber_design as cd
    from vcwing import data, roll, vlm

    t41 = data.table("4.1").set_index("parameter")["value"]
    ac = vcwing.citation_v()
    st = vlm.FlightState(alpha=np.radians(t41["alpha_deg"]), V=t41["V"], h=t41["h"],
                         delta_e=np.radians(t41["delta_e_deg"]))
    t0 = time.perf_counter()
    vlm.solve(ac, st)
    print(f"BLAS threads: {os.environ.get('OPENBLAS_NUM_THREADS')}")
    print(f"vlm.solve (lattice + kernel + LU): {time.perf_counter() - t0:.3f} s")
    t0 = time.perf_counter()
    roll.solve(ac, st)
    print(f"one-off kernel cache (vlm_cache) + first solve: {time.perf_counter() - t0:.3f} s")
    b0, bf, semi = cd.actuation_stations(ac)
    _, (y0, y1) = roll.aileron(ac)
    stations = roll.wing_stations(ac, st)
    laws = {"aileron": "aileron", "linear Eq 3.10": None,
            "plateau Sec 6.5": cd.aileron_span_law(y0, y1, semi, b0=b0)}
    rng = np.random.default_rng(0)
    worst = 0.0
    for name, law in laws.items():
        vals = iter(rng.uniform(-2.25, 2.25, args.repeat))
        med, mx = _timeit(lambda law=law, vals=vals: roll.setting(
            ac, st, law, next(vals) * (0.19 / 2.25 if law == "aileron" else 1.0),
            stations=stations, semispan=semi), args.repeat)
        worst = max(worst, mx)
        print(f"slider setting, {name:18s}: median {1e3 * med:7.1f} ms, worst {1e3 * mx:7.1f} ms")
    print(f"goal <= 200 ms per setting: {'met' if worst <= 0.2 else 'NOT met'}")
    med, _ = _timeit(lambda: roll.sweep(ac, st, "camber", np.linspace(-2.25, 2.25, 9)), 1)
    print(f"9-point camber sweep: {med:.2f} s")
    if not args.skip_optimizer:
        t0 = time.perf_counter()
        design = cd.spline_design(ac, st, n_coeffs=8)
        design.response()
        t1 = time.perf_counter()
        opt = cd.optimize_max_roll(design)
        cd.optimize_min_drag(design, 0.5 * abs(opt.predicted["Cl"]))
        t2 = time.perf_counter()
        print(f"optimizer: quadratic model {t1 - t0:.2f} s, two SLSQP runs + checks "
              f"{t2 - t1:.2f} s")


if __name__ == "__main__":
    main()
