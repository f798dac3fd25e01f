"""Benchmark of :mod:`rotations.batch` against its peers (a script, not a test).

Run from the repository root, after ``make setup``::

    .venv/bin/python benchmarks/bench.py                 # about a minute
    .venv/bin/python benchmarks/bench.py --sizes 1e3,1e5 --repeats 3

For each batch size N it times ``batch.multiply``, ``batch.rotate``,
``batch.slerp`` and ``batch.to_matrix`` against

* SciPy's ``Rotation`` (``r1 * r2``, ``r.apply(v)``, the pairwise slerp
  ``r0 * Rotation.from_rotvec(t * (r0.inv() * r1).as_rotvec())``,
  ``r.as_matrix()``),
* ``np.matmul`` on ``(N, 3, 3)`` stacks (to rotate vectors),
* numpy-quaternion (``import quaternion``), when it is installed,
* the textbook class :class:`rotations.Quaternion` on NumPy arrays,
* a memory-bandwidth reference measured in the same run:
  ``np.add(a, b, out=c)`` on three arrays whose bytes add up to the bytes
  the operation reads and writes (inputs + output).

The machine is shared and noisy, so every figure is the median of several
repeats, and within each repeat the candidates are interleaved (their order
rotates from one repeat to the next): a slow spell then hurts all the
candidates of a repeat alike, and the *ratios* stay meaningful.  Absolute
times are printed for information; the targets at the end are checked with
ratios only.  The exit status is 0 if every target passes, 1 otherwise.

Conventions: quaternions are scalar first, ``(w, x, y, z)``; SciPy is fed
``q[:, [1, 2, 3, 0]]`` (scalar last), numpy-quaternion is scalar first.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

try:
    import rotations  # noqa: F401
except ImportError:  # run from a clone without the editable install
    sys.path.insert(0, str(ROOT / "src"))

from rotations import Quaternion, batch  # noqa: E402

try:
    from scipy.spatial.transform import Rotation
except ImportError:  # the "test" extra is not installed
    Rotation = None

try:
    import quaternion as npq
except ImportError:  # numpy-quaternion is optional (the "dev" extra)
    npq = None

#: Shortest time of one measurement: fast calls are looped until they last
#: this long, and the time per call is reported.
MIN_MEASURE = 0.02

OPERATIONS = ("multiply", "rotate", "slerp", "to_matrix")


# ----------------------------------------------------------------------
# Data and candidates
# ----------------------------------------------------------------------
def unit_quaternions(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def bandwidth_reference(n_float64):
    """``np.add(a, b, out=c)`` moving ``n_float64`` numbers in all (a + b + c)."""
    size = max(1, round(n_float64 / 3))
    a, b, c = np.ones(size), np.full(size, 2.0), np.empty(size)
    return lambda: np.add(a, b, out=c)


def candidates(n, rng):
    """``{operation: [(name, callable), ...]}``; the batch entry comes first."""
    p, q = unit_quaternions(rng, n), unit_quaternions(rng, n)
    v = rng.normal(size=(n, 3))
    t = rng.random(n)
    out4, out3, out9 = np.empty((n, 4)), np.empty((n, 3)), np.empty((n, 3, 3))
    textbook_p, textbook_q = Quaternion.from_array(p), Quaternion.from_array(q)

    ops = {
        "multiply": [
            ("batch.multiply", lambda: batch.multiply(p, q)),
            ("batch.multiply(out=)", lambda: batch.multiply(p, q, out=out4)),
            ("bandwidth np.add", bandwidth_reference(12 * n)),
            ("textbook Quaternion", lambda: (textbook_p * textbook_q).as_array()),
        ],
        "rotate": [
            ("batch.rotate", lambda: batch.rotate(p, v)),
            ("batch.rotate(out=)", lambda: batch.rotate(p, v, out=out3)),
            ("bandwidth np.add", bandwidth_reference(10 * n)),
            ("textbook Quaternion", lambda: textbook_p.rotate(v)),
        ],
        "slerp": [
            ("batch.slerp", lambda: batch.slerp(p, q, t)),
            ("batch.slerp(out=)", lambda: batch.slerp(p, q, t, out=out4)),
            ("bandwidth np.add", bandwidth_reference(13 * n)),
        ],
        "to_matrix": [
            ("batch.to_matrix", lambda: batch.to_matrix(p)),
            ("batch.to_matrix(out=)", lambda: batch.to_matrix(p, out=out9)),
            ("bandwidth np.add", bandwidth_reference(13 * n)),
            ("textbook Quaternion", lambda: textbook_p.to_matrix()),
        ],
    }
    matrices = batch.to_matrix(p)
    ops["rotate"].append(
        ("np.matmul (N,3,3) stack", lambda: np.matmul(matrices, v[:, :, None]))
    )
    if Rotation is not None:
        r1 = Rotation.from_quat(p[:, [1, 2, 3, 0]])
        r2 = Rotation.from_quat(q[:, [1, 2, 3, 0]])
        tt = t[:, None]
        ops["multiply"].append(("SciPy r1 * r2", lambda: r1 * r2))
        ops["rotate"].append(("SciPy r.apply(v)", lambda: r1.apply(v)))
        ops["slerp"].append(
            (
                "SciPy pairwise formula",
                lambda: r1 * Rotation.from_rotvec(tt * (r1.inv() * r2).as_rotvec()),
            )
        )
        ops["to_matrix"].append(("SciPy r.as_matrix()", lambda: r1.as_matrix()))
    if npq is not None:
        n1, n2 = npq.as_quat_array(p), npq.as_quat_array(q)
        nv = npq.from_vector_part(v)
        # quaternion.slerp(R1, R2, t1, t2, t_out) rescales t and calls the C
        # ufunc np.slerp_vectorized(R1, R2, tau): time the ufunc itself.
        ops["multiply"].append(("numpy-quaternion p * q", lambda: n1 * n2))
        ops["rotate"].append(
            (
                "numpy-quaternion q v q*",
                lambda: npq.as_vector_part(n1 * nv * np.conjugate(n1)),
            )
        )
        ops["slerp"].append(
            ("numpy-quaternion slerp", lambda: np.slerp_vectorized(n1, n2, t))
        )
        ops["to_matrix"].append(
            ("numpy-quaternion matrix", lambda: npq.as_rotation_matrix(n1))
        )
    return ops


# ----------------------------------------------------------------------
# Timing
# ----------------------------------------------------------------------
def loops_for(fn):
    """Warm ``fn`` up and choose how many calls make one measurement."""
    start = time.perf_counter()
    fn()
    once = time.perf_counter() - start
    if once < MIN_MEASURE:  # fast: time a second, warm call
        start = time.perf_counter()
        fn()
        once = time.perf_counter() - start
    return max(1, math.ceil(MIN_MEASURE / max(once, 1e-9)))


def measure(fn, loops):
    start = time.perf_counter()
    for _ in range(loops):
        fn()
    return (time.perf_counter() - start) / loops


def time_all(ops, repeats):
    """Median seconds per call of every candidate, interleaved repeats."""
    plan = [(op, name, fn, loops_for(fn)) for op, cands in ops.items()
            for name, fn in cands]
    samples = {(op, name): [] for op, name, _, _ in plan}
    for r in range(repeats):
        shift = r % len(plan)
        for op, name, fn, loops in plan[shift:] + plan[:shift]:
            samples[op, name].append(measure(fn, loops))
    return {key: statistics.median(ts) for key, ts in samples.items()}


def import_cost(repeats):
    """Median seconds of ``import numpy`` and ``import rotations`` (fresh
    interpreters), and of ``import rotations.batch``."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        filter(None, [str(ROOT / "src"), env.get("PYTHONPATH")])
    )
    code = (
        "import time; t = time.perf_counter(); import {mod}; "
        "print(time.perf_counter() - t)"
    )
    modules = ("numpy", "rotations", "rotations.batch")
    samples = {m: [] for m in modules}
    for _ in range(repeats):
        for mod in modules:
            res = subprocess.run(
                [sys.executable, "-c", code.format(mod=mod)],
                capture_output=True, text=True, env=env, check=True,
            )
            samples[mod].append(float(res.stdout.strip()))
    return {m: statistics.median(ts) for m, ts in samples.items()}


# ----------------------------------------------------------------------
# Report
# ----------------------------------------------------------------------
def print_table(n, ops, times):
    print(f"\nN = {n:,}   (ms per call, median of interleaved repeats)")
    print(f"{'operation':<10} {'candidate':<27} {'time ms':>10} "
          f"{'x bandwidth':>12} {'peer / batch':>13}")
    for op, cands in ops.items():
        batch_time = times[op, cands[0][0]]
        bw = times[op, "bandwidth np.add"]
        for k, (name, _) in enumerate(cands):
            t = times[op, name]
            speed = f"{t / batch_time:12.2f}x" if k > 0 else f"{'1':>12}x"
            print(f"{op if k == 0 else '':<10} {name:<27} {t * 1e3:10.3f} "
                  f"{t / bw:12.2f} {speed:>13}")
    print("  (peer / batch > 1: batch is that many times faster than the peer)")


def check_targets(n, times, imports):
    """Print PASS/FAIL of each target; return True if all pass (or skip)."""
    def get(op, name):
        return times.get((op, name))

    rows = []

    def target(text, value, ok, skip=None):
        if skip:
            rows.append(("SKIP", text, skip))
        else:
            rows.append(("PASS" if ok else "FAIL", text, value))

    mul = get("multiply", "batch.multiply")
    bw = get("multiply", "bandwidth np.add")
    target("batch.multiply <= 4x the bandwidth reference",
           f"{mul / bw:.2f}x", mul / bw <= 4)
    sp = get("multiply", "SciPy r1 * r2")
    target("batch.multiply >= 50x faster than SciPy r1 * r2",
           sp and f"{sp / mul:.1f}x faster", sp and sp / mul >= 50,
           None if sp else "SciPy not installed")
    nq = get("multiply", "numpy-quaternion p * q")
    target("batch.multiply within 3x of numpy-quaternion",
           nq and f"{mul / nq:.2f}x its time", nq and mul / nq <= 3,
           None if nq else "numpy-quaternion not installed")
    rot = get("rotate", "batch.rotate")
    sp = get("rotate", "SciPy r.apply(v)")
    target("batch.rotate >= 1.2x faster than SciPy apply",
           sp and f"{sp / rot:.2f}x faster", sp and sp / rot >= 1.2,
           None if sp else "SciPy not installed")
    sl = get("slerp", "batch.slerp")
    sp = get("slerp", "SciPy pairwise formula")
    target("batch.slerp >= 20x faster than SciPy's pairwise formula",
           sp and f"{sp / sl:.1f}x faster", sp and sp / sl >= 20,
           None if sp else "SciPy not installed")
    nq = get("slerp", "numpy-quaternion slerp")
    target("batch.slerp no slower than numpy-quaternion slerp",
           nq and f"{nq / sl:.2f}x faster", nq and nq / sl >= 1,
           None if nq else "numpy-quaternion not installed")
    extra = imports["rotations"] - imports["numpy"]
    target("import rotations adds < 0.3 s beyond numpy",
           f"{extra:.3f} s", extra < 0.3)

    print(f"\nTargets (float64, N = {n:,}, ratios measured in this run)")
    for status, text, value in rows:
        print(f"  {status}  {text:<58} {value}")
    return all(status != "FAIL" for status, _, _ in rows)


def parse_sizes(text):
    try:
        sizes = [int(float(s)) for s in text.split(",") if s.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"sizes must be numbers separated by commas, e.g. 1e3,1e5, got {text!r}"
        ) from None
    if not sizes or min(sizes) < 1:
        raise argparse.ArgumentTypeError(f"sizes must be >= 1, got {text!r}")
    return sizes


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=parse_sizes, default=[1000, 100_000, 1_000_000],
                        help="batch sizes N, comma separated (default 1e3,1e5,1e6)")
    parser.add_argument("--repeats", type=int, default=5,
                        help="interleaved repeats per candidate (default 5)")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error("--repeats must be >= 1")

    print(f"rotations.batch benchmark: Python {sys.version.split()[0]}, "
          f"NumPy {np.__version__}, "
          f"SciPy {'absent' if Rotation is None else __import__('scipy').__version__}, "
          f"numpy-quaternion "
          f"{'absent (skipped)' if npq is None else npq.__version__}, "
          f"{os.cpu_count()} CPUs, block = {batch.BLOCK} rows")
    rng = np.random.default_rng(20240601)
    results = {}
    for n in args.sizes:
        ops = candidates(n, rng)
        times = time_all(ops, args.repeats)
        print_table(n, ops, times)
        results[n] = times
        del ops

    imports = import_cost(max(5, args.repeats))
    print("\nImport cost (fresh interpreter, median): "
          f"numpy {imports['numpy'] * 1e3:.1f} ms, "
          f"rotations {imports['rotations'] * 1e3:.1f} ms, "
          f"rotations.batch {imports['rotations.batch'] * 1e3:.1f} ms; "
          f"rotations beyond numpy: "
          f"{(imports['rotations'] - imports['numpy']) * 1e3:.1f} ms")

    n_target = 1_000_000 if 1_000_000 in results else max(results)
    if n_target != 1_000_000:
        print(f"\n(note: the targets are defined at N = 1,000,000; "
              f"checked here at N = {n_target:,})")
    ok = check_targets(n_target, results[n_target], imports)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
