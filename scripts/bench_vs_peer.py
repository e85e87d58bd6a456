#!/usr/bin/python3
"""Time capkit against the reference peer (pycapacity 2.1.7) in one run, on the same inputs.

For every case family under the bench-cases folder (capkit-case/1 files, `<case>/<index>.json`)
and every instance in it, this times
  - the peer: the pycapacity function of the instance's metric, called on the instance's inputs
    (converted to numpy once, outside the timing): one untimed warm-up call, then the median of
    --peer-repeat timed calls;
  - capkit: `capkit cases DIR --json --repeat N` on the same file (one warm-up solve and the median
    of N timed solves, measured inside capkit, so process start-up is not counted).
The two are interleaved instance by instance (the peer, then capkit, on the same file), and with
--rounds R the whole family is measured R times over and each instance's time is the median of its
R rounds, so that a drift of the machine's speed during the run reaches both tools alike. Other work on the machine still slows the peer's long calls far more than capkit's short
solves (measured: at a load average of ~7 on 2 cores the peer took 2-4x longer, capkit about the
same), so run it on a quiet machine; the footer and the JSON give the load average.

It prints a markdown table, per family: the medians over the instances, the ratio peer / capkit
(capkit's speed-up), the peer's timing stored in the case files (taken on the reference machine)
and a check column: whether the peer's result here matches the reference
result stored in the case files (vertex count and support in fixed directions for polytopes, the
shape matrix R diag(r²) Rᵀ for ellipsoids), which shows that the peer was called correctly.

human_joint_torques_4dof takes the peer ~12 s an instance: by default only its first instance is
run, with one timed peer call and no warm-up; --skip-slow leaves it out.

Needs Debian's python3-numpy, python3-scipy, python3-cvxopt and python3-matplotlib (the peer
imports matplotlib in its package __init__); run with /usr/bin/python3.

Usage: bench_vs_peer.py CAPKIT [--cases DIR] [--peer DIR] [--case GLOB]... [--repeat N]
                               [--peer-repeat N] [--rounds R] [--skip-slow] [--json FILE]
"""
import argparse
import fnmatch
import functools
import importlib
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cvxopt
import numpy as np
import scipy

ROOT = Path(__file__).resolve().parent.parent
SLOW_CASES = {"human_joint_torques_4dof"}
# capkit's IchmOptions::tolerance default, used when a case gives no tolerance so that both
# tools compute the same set.
DEFAULT_TOLERANCE = 1e-3
# Largest accepted difference between the peer's result here and the stored reference, relative
# to the reference's size (bounding-box diagonal, or the norm of the ellipsoid's shape matrix).
CHECK_TOLERANCE = 1e-6


def tolerance(options):
    return options.get("tolerance", DEFAULT_TOLERANCE)


def two_arm_biases(x):
    """t_bias and t_bias2 of the two-arm force cases; a missing one is zero when the other is given
    (the peer's intersection needs both or neither)."""
    t1, t2 = x.get("t_bias"), x.get("t_bias2")
    if t1 is None and t2 is None:
        return None, None
    zero = np.zeros(x["J"].shape[1])
    return (zero if t1 is None else t1), (zero if t2 is None else t2)


def peer_call(pycapacity, metric, x, options):
    """The peer's function for `metric`, bound to the numpy inputs `x` and the case options.

    Arguments are passed by name: the peer orders robot limits (max, min) and human ones (min, max).
    Bias conventions agree: both subtract t_bias from the torque limits (robot) and solve
    J^T f = N F - tau_bias (human; the peer's ICHM subtracts its `bias`).
    """
    robot, human = pycapacity.robot, pycapacity.human
    if metric == "robot.velocity_polytope":
        return functools.partial(robot.velocity_polytope, x["J"], dq_max=x["dq_max"], dq_min=x["dq_min"])
    if metric == "robot.acceleration_polytope":
        return functools.partial(robot.acceleration_polytope, x["J"], x["M"], t_max=x["t_max"],
                                 t_min=x["t_min"], t_bias=x.get("t_bias"))
    if metric == "robot.force_polytope":
        return functools.partial(robot.force_polytope, x["J"], t_max=x["t_max"], t_min=x["t_min"],
                                 t_bias=x.get("t_bias"))
    if metric in ("robot.force_polytope_sum", "robot.force_polytope_intersection"):
        function = robot.force_polytope_sum if metric.endswith("sum") else robot.force_polytope_intersection
        t1_bias, t2_bias = two_arm_biases(x)
        return functools.partial(function, x["J"], x["J2"], t1_max=x["t_max"], t1_min=x["t_min"],
                                 t2_max=x.get("t_max2", x["t_max"]), t2_min=x.get("t_min2", x["t_min"]),
                                 t1_bias=t1_bias, t2_bias=t2_bias)
    if metric == "robot.reachable_space_approximation":
        return functools.partial(robot.reachable_space_approximation, M=x["M"], J=x["J"], q0=x.get("q0"),
                                 horizon=options["horizon"], t_max=x["t_max"], t_min=x["t_min"],
                                 t_bias=x.get("t_bias"), q_max=x.get("q_max"), q_min=x.get("q_min"),
                                 dq_max=x.get("dq_max"), dq_min=x.get("dq_min"), x0=x.get("x0"),
                                 A_x=x.get("A_x"), b_x=x.get("b_x"),
                                 options={"tolerance": tolerance(options)})
    if metric == "robot.velocity_ellipsoid":
        return functools.partial(robot.velocity_ellipsoid, x["J"], dq_max=x["dq_max"])
    if metric == "robot.acceleration_ellipsoid":
        return functools.partial(robot.acceleration_ellipsoid, x["J"], x["M"], t_max=x["t_max"])
    if metric == "robot.force_ellipsoid":
        return functools.partial(robot.force_ellipsoid, x["J"], t_max=x["t_max"])
    if metric == "human.force_polytope":
        return functools.partial(human.force_polytope, x["J"], x["N"], F_min=x["F_min"], F_max=x["F_max"],
                                 tol=tolerance(options), torque_bias=x.get("tau_bias"))
    if metric == "human.velocity_polytope":
        return functools.partial(human.velocity_polytope, x["J"], N=x["N"], dl_min=x["dl_min"],
                                 dl_max=x["dl_max"], dq_max=x.get("dq_max"), dq_min=x.get("dq_min"),
                                 tol=tolerance(options))
    if metric == "human.acceleration_polytope":
        return functools.partial(human.acceleration_polytope, x["J"], x["N"], x["M"], F_min=x["F_min"],
                                 F_max=x["F_max"], tol=tolerance(options),
                                 options={"algorithm": options.get("algorithm", "hpsm")})
    if metric == "human.joint_torques_polytope":
        return functools.partial(human.joint_torques_polytope, x["N"], F_min=x["F_min"], F_max=x["F_max"])
    raise KeyError(f"no peer function for metric '{metric}'")


def time_calls(call, repeat, warm_up=True):
    """(median ms of `repeat` timed calls after an optional untimed warm-up, the last result)."""
    if warm_up:
        call()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        times.append((time.perf_counter() - start) * 1e3)
    return statistics.median(times), result


def support_directions(dim, count=32):
    """The ± unit axes and `count` seeded random unit directions (rows)."""
    random = np.random.default_rng(0).normal(size=(count, dim))
    return np.vstack((np.eye(dim), -np.eye(dim), random / np.linalg.norm(random, axis=1, keepdims=True)))


def check_against_reference(result, reference):
    """'ok', 'no reference', or a short description of how the peer's result differs from it."""
    if reference.get("vertices"):
        expected, got = np.array(reference["vertices"]), np.asarray(result.vertices)
        problems = []
        if got.shape[1] != expected.shape[1]:
            problems.append(f"{got.shape[1]} vertices, reference {expected.shape[1]}")
        directions = support_directions(expected.shape[0])
        size = np.linalg.norm(expected.max(axis=1) - expected.min(axis=1)) or 1.0
        gap = np.max(np.abs((directions @ got).max(axis=1) - (directions @ expected).max(axis=1))) / size
        if gap > CHECK_TOLERANCE:
            problems.append(f"support off by {gap:.1e} of the diagonal")
        return "; ".join(problems) or "ok"
    if reference.get("radii"):
        def shape(radii, rotation):
            rotation = np.asarray(rotation)
            return rotation @ np.diag(np.asarray(radii) ** 2) @ rotation.T
        expected = shape(reference["radii"], reference["rotation"])
        gap = np.linalg.norm(shape(result.radii, result.rotation) - expected) / np.linalg.norm(expected)
        return "ok" if gap <= CHECK_TOLERANCE else f"ellipsoid off by {gap:.1e}"
    return "no reference"


def time_peer(pycapacity, case, repeat, warm_up):
    """Peer timing and check of one instance: {'peer_ms', 'check'} or {'peer_error'}."""
    inputs = {name: np.array(value, dtype=float) for name, value in case["inputs"].items()}
    try:
        call = peer_call(pycapacity, case["metric"], inputs, case.get("options", {}))
        ms, result = time_calls(call, repeat, warm_up)
    except Exception as error:  # reported in the table; the other instances still run
        return {"peer_error": f"{type(error).__name__}: {error}"}
    return {"peer_ms": ms, "check": check_against_reference(result, case["reference"])}


def time_capkit(capkit, path, repeat):
    """capkit timing of one instance: {'capkit_ms', 'capkit_hausdorff_rel'} or {'capkit_error'}."""
    with tempfile.TemporaryDirectory() as folder:  # `capkit cases` takes folders: one holding this file
        os.symlink(path.resolve(), Path(folder) / path.name)
        run = subprocess.run([str(capkit), "cases", folder, "--json", "--repeat", str(repeat)],
                             capture_output=True, text=True)
    if run.returncode != 0:
        return {"capkit_error": (run.stderr.strip() or f"exit code {run.returncode}").splitlines()[-1]}
    row = json.loads(run.stdout)[0]
    if "error" in row:
        return {"capkit_error": row["error"]}
    return {"capkit_ms": row["median_ms"], "capkit_hausdorff_rel": row["max_hausdorff_rel"]}


def median_of(instances, key):
    values = [i[key] for i in instances if key in i]
    return statistics.median(values) if values else None


def run_family(name, paths, pycapacity, args):
    """Times one family: the peer on all its instances, then capkit on the same instances."""
    slow = name in SLOW_CASES
    cases = [json.loads(p.read_text()) for p in paths]
    instances = [{"file": f"{name}/{path.name}", "metric": case["metric"],
                  "reference_ms": case["reference"].get("time_ms")} for path, case in zip(paths, cases)]
    rounds = 1 if slow else args.rounds
    for _ in range(rounds):  # each round: every instance by the peer, then by capkit, back to back
        for path, case, instance in zip(paths, cases, instances):
            for measured in (time_peer(pycapacity, case, 1 if slow else args.peer_repeat, warm_up=not slow),
                             time_capkit(args.capkit, path, args.repeat)):
                for key, value in measured.items():
                    if key.endswith("_ms"):
                        instance.setdefault(key + "_rounds", []).append(value)
                    else:
                        instance[key] = value
    for instance in instances:  # an instance's time: the median over the rounds
        for key in ("peer_ms", "capkit_ms"):
            if key + "_rounds" in instance:
                instance[key] = statistics.median(instance[key + "_rounds"])
    capkit_ms, peer_ms = median_of(instances, "capkit_ms"), median_of(instances, "peer_ms")
    notes = sorted({f"{i['file']}: {i['check']}" for i in instances if i.get("check") not in (None, "ok")} |
                   {f"{i['file']}: peer {i['peer_error']}" for i in instances if "peer_error" in i} |
                   {f"{i['file']}: capkit {i['capkit_error']}" for i in instances if "capkit_error" in i})
    if all(i.get("check") == "no reference" for i in instances):
        notes = ["no reference result to compare"]
    return {"case": name, "metric": cases[0]["metric"], "instances": instances,
            "capkit_median_ms": capkit_ms, "peer_median_ms": peer_ms,
            "ratio": peer_ms / capkit_ms if capkit_ms and peer_ms else None,
            "reference_median_ms": median_of(instances, "reference_ms"),
            "peer_calls": "1, no warm-up (slow case)" if slow else f"1 warm-up + median of {args.peer_repeat}",
            "check": "; ".join(notes) or "ok"}


def families(cases_dir, patterns, skip_slow):
    """{case name: sorted instance files} for the families that match the patterns (of a slow
    family only its first instance, or none with skip_slow)."""
    found = {}
    for folder in sorted(p for p in cases_dir.iterdir() if p.is_dir()):
        if patterns and not any(fnmatch.fnmatch(folder.name, p) for p in patterns):
            continue
        if skip_slow and folder.name in SLOW_CASES:
            continue
        files = sorted(folder.glob("*.json"))[:1 if folder.name in SLOW_CASES else None]
        if files:
            found[folder.name] = files
    return found


def number(value, digits=4):
    """`value` with about `digits` significant digits and no exponent; '-' for None."""
    if value is None:
        return "-"
    if value == 0:
        return "0"
    return f"{value:.{max(0, digits - 1 - math.floor(math.log10(abs(value))))}f}"


def markdown_table(rows):
    lines = ["| case | instances | capkit median ms | peer median ms | ratio (peer/capkit) "
             "| peer stored ms | peer check |",
             "| --- | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in rows:
        lines.append(f"| {r['case']} | {len(r['instances'])} | {number(r['capkit_median_ms'])} "
                     f"| {number(r['peer_median_ms'])} | {number(r['ratio'], 3)} "
                     f"| {number(r['reference_median_ms'])} | {r['check']} |")
    return "\n".join(lines)


def import_peer(peer_dir):
    """Imports pycapacity from its source folder (never installed, never copied)."""
    os.environ.setdefault("MPLBACKEND", "Agg")  # the peer's __init__ imports its matplotlib plots
    sys.path.insert(0, str(peer_dir.resolve()))
    return importlib.import_module("pycapacity")


def environment(pycapacity, args, load_before):
    """Versions, machine, settings, and the 1-minute load average before and after the run (other
    work on the machine skews the timings)."""
    return {"load_average_before": load_before, "load_average_after": os.getloadavg()[0],
            "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
            "cvxopt": cvxopt.__version__, "peer": Path(pycapacity.__file__).parent.parent.name,
            "machine": platform.machine(), "cores": os.cpu_count(), "capkit_repeat": args.repeat,
            "peer_repeat": args.peer_repeat, "rounds": args.rounds}


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("capkit", type=Path, help="the capkit binary")
    parser.add_argument("--cases", type=Path, default=ROOT.parent / "shared" / "bench-cases",
                        help="the bench-cases folder (default: ../shared/bench-cases from the project root)")
    parser.add_argument("--peer", type=Path, default=ROOT.parent / "shared" / "peer" / "pycapacity-2.1.7",
                        help="the peer's source folder (default: ../shared/peer/pycapacity-2.1.7)")
    parser.add_argument("--case", action="append", default=[], metavar="GLOB",
                        help="only the case families matching GLOB (repeatable), e.g. 'robot_*'")
    parser.add_argument("--repeat", type=int, default=5, help="capkit's timed solves an instance (default 5)")
    parser.add_argument("--peer-repeat", type=int, default=3, help="the peer's timed calls an instance (default 3)")
    parser.add_argument("--rounds", type=int, default=1,
                        help="measure each family this many times over, alternating the tools (default 1; "
                             + ", ".join(sorted(SLOW_CASES)) + ": always 1)")
    parser.add_argument("--skip-slow", action="store_true",
                        help="leave out " + ", ".join(sorted(SLOW_CASES)) + " (else: its first instance, once)")
    parser.add_argument("--json", type=Path, metavar="FILE", help="also write the results as JSON to FILE")
    args = parser.parse_args()
    if args.repeat < 1 or args.peer_repeat < 1 or args.rounds < 1:
        parser.error("--repeat, --peer-repeat and --rounds need a number >= 1")
    if not os.access(args.capkit, os.X_OK):
        parser.error(f"{args.capkit}: not an executable capkit binary")
    return args


def main():
    args = parse_arguments()
    pycapacity = import_peer(args.peer)
    selected = families(args.cases, args.case, args.skip_slow)
    if not selected:
        sys.exit(f"no case family under {args.cases} matches {args.case}")
    load_before = os.getloadavg()[0]
    rows = []
    for name, paths in selected.items():
        print(f"{name}: {len(paths)} instance(s) ...", file=sys.stderr, flush=True)
        rows.append(run_family(name, paths, pycapacity, args))
    print(markdown_table(rows))
    print(f"\ncapkit: 1 warm-up + median of {args.repeat} solves an instance (timed inside capkit); "
          f"peer: 1 warm-up + median of {args.peer_repeat} calls ({', '.join(sorted(SLOW_CASES))}: its first "
          f"instance, one call, no warm-up); {args.rounds} round(s), an instance's time the median over "
          "them; per family the median over its instances; 'peer stored ms': "
          "the timings stored in the case files (reference machine). "
          f"Load average (1 min) before / after: {load_before:.2f} / {os.getloadavg()[0]:.2f}.")
    if args.json:
        args.json.write_text(json.dumps({"environment": environment(pycapacity, args, load_before), "families": rows},
                                        indent=1) + "\n")


if __name__ == "__main__":
    main()
