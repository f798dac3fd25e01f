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
candidates of a repeat alike, and the *ratios* stay meaningful.  Times are
CPU time of this process by default (``--clock wall`` for wall-clock time):
wall-clock time also counts the moments when other processes hold the CPU,
which hits a 10 ms call and a 1 s call unequally.  Absolute times are
printed for information; the targets at the end are checked with ratios
only (the ratio of the medians, and the range of the per-repeat ratios).
The exit status is 0 if every target passes, 1 otherwise.

``batch.multiply`` runs the optional compiled kernel
(``src/rotations/_chamilton.c``, one pass over the rows) when it is built,
and the table then also times its NumPy path (``batch.KERNEL = "NumPy"``)
as "batch NumPy path", for comparison; the header line says which kernel
is in use.  The targets are checked on ``batch.multiply`` as installed.

Where the NumPy path's time goes (N = 1e6, block 8192 rows, CPU time per
pass summed over the blocks, on the 2-core AMD EPYC of the course's VM, 1
MiB L2 per core; the machine was shared, so +-15 %): the bandwidth
reference takes 3.4-4.4 ms, the whole path 11-13 ms.  Leaving out one
pass at a time: the pass that first touches q and out costs 2.1 ms, the
six others 0.9-1.6 ms each, and making the views 0.4 ms.  The passes in
cache run at about 1.5 ns per complex element on the strided columns
``a = p[:, 0:2]`` (0.8 ns on contiguous ones), because each strided pass
moves every cache line of its operands for half of their numbers.  Blocks
of 4k-64k rows measured within 5 % of each other; 1k rows lose to the
Python overhead (about 0.5 us per ufunc call), 256k rows and whole arrays
to the memory bandwidth.  Forms that make the passes contiguous
cost what they save: ``(a c, a d)`` in one broadcast call with
``order="F"`` measured within 5 % of the seven passes, and a transposed
``(2, m)`` copy of a block costs 1.5 ns per row and array (three of them);
a batched ``np.vecdot``, ``np.matvec`` or ``np.einsum`` over the pairs
takes 8-40 ns per row, and a BLAS ``zgbmv`` on the diagonal 8-10 ns.  So
no NumPy form reached 2.5x the bandwidth reference on this machine; one
pass in C runs at it, as numpy-quaternion does.

Conventions: quaternions are scalar first, ``(w, x, y, z)``; SciPy is fed
``q[:, [1, 2, 3, 0]]`` (scalar last), numpy-quaternion is scalar first.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _reexec_in_project_venv():
    """Run again with the project's ``.venv`` interpreter if there is one.

    So that ``python benchmarks/bench.py`` (any Python) after ``make setup``
    measures the packages of the project's environment.
    """
    venv = ROOT / ".venv"
    if Path(sys.prefix).resolve() == venv.resolve():
        return
    for rel in ("bin/python", "Scripts/python.exe"):
        python = venv / rel
        if python.exists():
            print(f"(running with {python.relative_to(ROOT)})", flush=True)
            os.execv(str(python), [str(python), str(Path(__file__).resolve()),
                                   *sys.argv[1:]])


if __name__ == "__main__":
    _reexec_in_project_venv()

import numpy as np  # noqa: E402 (after the re-exec: any Python may start us)

try:
    import rotations  # noqa: F401
except ImportError:  # run from a clone without the editable install
    sys.path.insert(0, str(ROOT / "src"))

from rotations import Quaternion, batch  # noqa: E402
from rotations_course.timing import ratio, time_rounds  # noqa: E402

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

#: The clocks of ``--clock``.  CPU time of this process is the default: on a
#: shared machine, wall-clock time also counts the moments when other
#: processes hold the CPU, which hits a 10 ms call and a 1 s call unequally.
CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}
clock = CLOCKS["cpu"]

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


def numpy_path(p, q):
    """``batch.multiply`` by its NumPy path, although the kernel is built."""
    kernel, batch.KERNEL = batch.KERNEL, "NumPy"
    try:
        return batch.multiply(p, q)
    finally:
        batch.KERNEL = kernel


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
    if batch.KERNEL == "C":
        ops["multiply"].insert(2, ("batch NumPy path", lambda: numpy_path(p, q)))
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
# Timing (rotations_course.timing: interleaved rounds, rotating order)
# ----------------------------------------------------------------------
#: Candidates slower than this (one call, in seconds) are timed in at most
#: SLOW_REPEATS repeats, to keep the default run near a minute.  Their
#: spread over repeats is a few percent (see the targets' ranges), far
#: below the margins of the targets.
SLOW_CALL = 0.5
SLOW_REPEATS = 3


def time_all(ops, repeats, limit_slow=True):
    """``{(operation, name): [seconds per call, one per repeat]}``, interleaved.

    With ``limit_slow``, candidates slower than ``SLOW_CALL`` get at most
    ``SLOW_REPEATS`` repeats (the ratios then use the common repeats).
    """
    cases = {(op, name): fn for op, cands in ops.items() for name, fn in cands}
    flat = time_rounds({f"{op}\0{name}": fn for (op, name), fn in cases.items()},
                       repeat=repeats, target=MIN_MEASURE, clock=clock,
                       slow=(SLOW_CALL, SLOW_REPEATS) if limit_slow else None)
    return {tuple(key.split("\0")): ts for key, ts in flat.items()}


def import_cost(repeats):
    """Median seconds of ``import numpy`` and ``import rotations`` (fresh
    interpreters), and of ``import rotations.batch``."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        filter(None, [str(ROOT / "src"), env.get("PYTHONPATH")])
    )
    timer = "process_time" if clock is time.process_time else "perf_counter"
    code = (
        f"import time; t = time.{timer}(); import {{mod}}; "
        f"print(time.{timer}() - t)"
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
    print(f"\nN = {n:,}   (ms per call, median of the interleaved repeats)")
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
    print("  (peer / batch > 1: batch is that many times faster than the peer; "
          f"candidates slower than {SLOW_CALL} s per call: {SLOW_REPEATS} repeats)")


#: The targets: (text, operation, slower candidate, faster candidate, test
#: on the ratio slow / fast, unit printed, what may be missing).
TARGETS = [
    ("batch.multiply <= 2.5x the bandwidth reference",
     "multiply", "batch.multiply", "bandwidth np.add", lambda x: x <= 2.5, "x its time", ""),
    ("batch.multiply >= 50x faster than SciPy r1 * r2",
     "multiply", "SciPy r1 * r2", "batch.multiply", lambda x: x >= 50, "x faster", "SciPy"),
    ("batch.multiply within 2.5x of numpy-quaternion",
     "multiply", "batch.multiply", "numpy-quaternion p * q", lambda x: x <= 2.5,
     "x its time", "numpy-quaternion"),
    ("batch.rotate >= 1.2x faster than SciPy apply",
     "rotate", "SciPy r.apply(v)", "batch.rotate", lambda x: x >= 1.2, "x faster", "SciPy"),
    ("batch.slerp >= 20x faster than SciPy's pairwise formula",
     "slerp", "SciPy pairwise formula", "batch.slerp", lambda x: x >= 20, "x faster", "SciPy"),
    ("batch.slerp no slower than numpy-quaternion slerp",
     "slerp", "numpy-quaternion slerp", "batch.slerp", lambda x: x >= 1, "x faster",
     "numpy-quaternion"),
]

#: Repeats of the re-run of a failing target (its two candidates only).
RERUN_REPEATS = 9


def check_targets(n, samples, imports, ops=None, rerun=True):
    """Print PASS/FAIL of each target; return True if all pass (or skip).

    A ratio is the ratio of the medians of the interleaved repeats; the
    range after it is the spread of the ratios of the two candidates within
    each repeat.  A target that fails is timed again, its two candidates
    alone, in ``RERUN_REPEATS`` interleaved repeats (``ops`` gives the
    callables): only if it fails again is it called a failure.
    """
    rows = []
    for text, op, slow, fast, ok, unit, missing in TARGETS:
        if (op, slow) not in samples or (op, fast) not in samples:
            rows.append(("SKIP", text, f"({missing} not installed)"))
            continue
        r = ratio(samples, (op, slow), (op, fast))
        value = f"{r.value:.2f}{unit}  (per repeat {r.low:.2f}-{r.high:.2f})"
        if ok(r.value):
            rows.append(("PASS", text, value))
            continue
        if not rerun or ops is None:
            rows.append(("FAIL", text, value))
            continue
        fns = dict(ops[op])
        again = time_all({op: [(slow, fns[slow]), (fast, fns[fast])]}, RERUN_REPEATS,
                         limit_slow=False)
        r2 = ratio(again, (op, slow), (op, fast))
        status = "PASS" if ok(r2.value) else "FAIL"
        rows.append((status, text, f"{value}; re-run {r2.value:.2f}{unit} "
                                   f"({r2.low:.2f}-{r2.high:.2f})"))
    extra = imports["rotations"] - imports["numpy"]
    rows.append(("PASS" if extra < 0.3 else "FAIL",
                 "import rotations adds < 0.3 s beyond numpy", f"{extra:.3f} s"))

    print(f"\nTargets (float64, N = {n:,}, ratios measured in this run; a failing "
          f"target is re-run, {RERUN_REPEATS} repeats, before it is called a failure)")
    for status, text, value in rows:
        print(f"  {status}  {text:<56} {value}")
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
    parser.add_argument("--clock", choices=sorted(CLOCKS), default="cpu",
                        help="cpu: CPU time of this process (default; robust "
                             "on a shared machine), wall: perf_counter")
    parser.add_argument("--no-rerun", action="store_true",
                        help="do not re-run a failing target before calling it a failure")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error("--repeats must be >= 1")
    global clock
    clock = CLOCKS[args.clock]

    print(f"rotations.batch benchmark: Python {sys.version.split()[0]}, "
          f"NumPy {np.__version__}, "
          f"SciPy {'absent' if Rotation is None else __import__('scipy').__version__}, "
          f"numpy-quaternion "
          f"{'absent (skipped)' if npq is None else npq.__version__}, "
          f"{os.cpu_count()} CPUs, multiply kernel = {batch.KERNEL}, "
          f"block = {batch.BLOCK} rows, "
          f"clock = {args.clock}")
    rng = np.random.default_rng(20240601)
    for name in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"):
        if os.environ.get(name):
            print(f"(note: {name}={os.environ[name]} is set: it may slow the BLAS "
                  "behind np.matmul; the batch functions use no BLAS)")
    n_target = 1_000_000 if 1_000_000 in args.sizes else max(args.sizes)
    results, target_ops = {}, None
    for n in args.sizes:
        ops = candidates(n, rng)
        samples = time_all(ops, args.repeats)
        times = {key: statistics.median(ts) for key, ts in samples.items()}
        print_table(n, ops, times)
        results[n] = samples
        if n == n_target:
            target_ops = ops
        del ops

    imports = import_cost(max(5, args.repeats))
    print("\nImport cost (fresh interpreter, median): "
          f"numpy {imports['numpy'] * 1e3:.1f} ms, "
          f"rotations {imports['rotations'] * 1e3:.1f} ms, "
          f"rotations.batch {imports['rotations.batch'] * 1e3:.1f} ms; "
          f"rotations beyond numpy: "
          f"{(imports['rotations'] - imports['numpy']) * 1e3:.1f} ms")

    if n_target != 1_000_000:
        print(f"\n(note: the targets are defined at N = 1,000,000; "
              f"checked here at N = {n_target:,})")
    ok = check_targets(n_target, results[n_target], imports, target_ops,
                       rerun=not args.no_rerun)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
