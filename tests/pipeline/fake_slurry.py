#!/usr/bin/env python3
"""A stand-in for `slurry` that honours schemas/run_dir.md (run, resume, info, --version).

It writes spec.yaml, series.csv (relaxation transient + AR(1) noise), progress.json and
restart/restart_<step>.h5 (text, not HDF5), exits 0/2/3/4/5 as documented, writes a restart file
on SIGTERM/SIGINT and exits 5. Every invocation is appended to DIR/invocations.log.
Needs only the Python standard library (reads the block YAML that `campaign` writes; writes
spec.yaml as JSON, which is YAML). Knobs (environment): FAKE_SLURRY_SLEEP seconds per sample row (default 0.002);
suspension.re_inf >= 40 diverges at t = 1.
"""
import json, math, os, random, signal, sys, time


def scalar(v):
    v = v.strip()
    if len(v) >= 2 and v[0] == v[-1] and v[0] in "'\"":
        return v[1:-1]
    if v in ("true", "false"):
        return v == "true"
    try:
        return int(v)
    except ValueError:
        pass
    try:
        return float(v)
    except ValueError:
        return v


def load_yaml(path):
    """Block-style nested maps of scalars (what yaml-cpp emits for a run spec), or JSON."""
    text = open(path).read()
    if text.lstrip().startswith("{"):
        return json.loads(text)
    root, stack = {}, [(-1, None)]
    stack[0] = (-1, root)
    for line in text.splitlines():
        if not line.strip() or line.lstrip().startswith("#") or line.strip() == "---":
            continue
        ind = len(line) - len(line.lstrip())
        key, _, val = line.strip().partition(":")
        while stack[-1][0] >= ind:
            stack.pop()
        parent = stack[-1][1]
        if val.strip() == "":
            parent[key] = {}
            stack.append((ind, parent[key]))
        else:
            parent[key] = scalar(val)
    return root

VERSION = "fake-slurry 1.0"
STEPS_PER_SAMPLE = 10
COLUMNS = ["t", "step", "us", "us_seen", "ux", "uy", "uz", "upx", "upy", "upz", "mean_ux", "mean_upx",
           "momentum_x", "momentum_y", "momentum_z", "momentum_correction_x", "liquid_mass",
           "max_u_lattice", "max_overlap_d", "clipped_cells"]
TANK_COLUMNS = ["revolutions", "step", "power_number", "kinetic_energy", "liquid_mass", "max_u_over_tip",
                "suspended_fraction", "cloud_height", "mean_height", "floor_fraction", "max_overlap_d"]


def flatten(d, prefix=""):
    out = {}
    for k, v in (d or {}).items():
        if k in ("derived", "solver_version") and not prefix:
            continue
        p = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, dict):
            out.update(flatten(v, p))
        else:
            out[p] = v
    return out


def nest(flat):
    root = {}
    for k, v in flat.items():
        cur = root
        parts = k.split(".")
        for p in parts[:-1]:
            cur = cur.setdefault(p, {})
        cur[parts[-1]] = v
    return root


def parse_sets(args):
    sets, rest, i = {}, [], 0
    while i < len(args):
        if args[i] == "--set":
            k, v = args[i + 1].split("=", 1)
            sets[k] = scalar(v)
            i += 2
        else:
            rest.append(args[i])
            i += 1
    return sets, rest


def getf(spec, key, default):
    v = spec.get(key, default)
    if v == "inf":
        return float("inf")
    return float(v)


def info(spec):
    nx = int(round(getf(spec, "numerics.d_over_dx", 1) / getf(spec, "suspension.d_over_nx", 1 / 24)))
    nx += nx % 2
    cells = [nx, nx // 2, nx // 2]
    n = cells[0] * cells[1] * cells[2]
    steps = int(round(getf(spec, "run.duration", 50) / getf(spec, "run.sample_every", 0.1))) * STEPS_PER_SAMPLE
    scene = spec.get("scene", "periodic_settling")
    liquid_tank = scene == "stirred_tank" and getf(spec, "tank.solids_fraction", 0.0) == 0.0  # the liquid alone
    return {"scene": scene, "cells": cells, "n_cells": n, "particles": 0 if liquid_tank else 400,
            "total_steps": steps,
            "steps_per_d_over_u_inf": STEPS_PER_SAMPLE / getf(spec, "run.sample_every", 0.1)}


def atomic_write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv):
    if not argv:
        print("usage: fake_slurry run|resume|info", file=sys.stderr)
        return 1
    if argv[0] == "--version":
        print(VERSION)
        return 0
    cmd, args = argv[0], argv[1:]
    sets, rest = parse_sets(args)
    if cmd == "info":
        spec = flatten(load_yaml(rest[0]))
        spec.update(sets)
        print(json.dumps(info(spec)))
        return 0
    if cmd == "run":
        if "--out" not in rest:
            return 1
        out = rest[rest.index("--out") + 1]
        try:
            spec = flatten(load_yaml(rest[0]))
        except OSError as e:
            print(f"slurry: cannot read spec: {e}", file=sys.stderr)
            return 2
        spec.update(sets)
        os.makedirs(out, exist_ok=True)
        if os.path.exists(os.path.join(out, "series.csv")):
            print(f"slurry: {out} holds an earlier run; use `slurry resume {out}`", file=sys.stderr)
            return 4
        start_step = 0
        wall_before = core_before = 0.0
    elif cmd == "resume":
        out = rest[0]
        try:
            spec = flatten(load_yaml(os.path.join(out, "spec.yaml")))
        except OSError:
            print(f"slurry: {out}/spec.yaml missing", file=sys.stderr)
            return 4
        spec.update(sets)
        rdir = os.path.join(out, "restart")
        files = sorted(os.listdir(rdir), key=lambda f: int(f.split("_")[1].split(".")[0])) if os.path.isdir(rdir) else []
        if not files:
            print("slurry: no restart file", file=sys.stderr)
            return 4
        start_step = int(files[-1].split("_")[1].split(".")[0])
        with open(os.path.join(rdir, files[-1])) as f:  # the cost so far, as the solver's restart file holds it
            kv = dict(l.split("=", 1) for l in f.read().split() if "=" in l)
        wall_before, core_before = float(kv.get("wall", 0)), float(kv.get("core", 0))
    else:
        return 1
    with open(os.path.join(out, "invocations.log"), "a") as f:
        f.write(f"{cmd} {start_step}\n")

    d = nest(spec)
    d["derived"] = info(spec)
    d["solver_version"] = VERSION
    atomic_write(os.path.join(out, "spec.yaml"), json.dumps(d, indent=1))
    dt = getf(spec, "run.sample_every", 0.1)
    total = int(round(getf(spec, "run.duration", 50) / dt)) * STEPS_PER_SAMPLE
    restart_every = max(1, int(round(getf(spec, "run.restart_every", 10) / dt))) * STEPS_PER_SAMPLE
    sleep = float(os.environ.get("FAKE_SLURRY_SLEEP", "0.002"))
    seed = int(spec.get("run.seed", 1))
    diverge = getf(spec, "suspension.re_inf", 1.85) >= 40
    phi = getf(spec, "suspension.solids_fraction", 0.35)
    lam = getf(spec, "numerics.lambda_over_d", 1.5)
    mean_us = 0.15 - 0.01 * (1.0 / lam if lam != float("inf") else 0) + 0.1 * (0.35 - phi)

    tank = spec.get("scene") == "stirred_tank"  # the tank's own series (schemas/run_dir.md), over revolutions
    columns = TANK_COLUMNS if tank else COLUMNS
    series = os.path.join(out, "series.csv")
    rows = []
    if os.path.exists(series) and start_step > 0:
        with open(series) as f:
            lines = f.read().splitlines()
        rows = [l for l in lines[1:] if l and int(float(l.split(",")[1])) <= start_step]
    with open(series, "w") as f:
        f.write(",".join(columns) + "\n")
        for l in rows:
            f.write(l + "\n")
    t0 = time.time()
    state = {"step": start_step}

    def progress(st, msg=""):  # wall_s, core_seconds, cell_updates cumulative over attempts, as the solver's
        wall = time.time() - t0
        done = state["step"] - start_step
        rate = done / wall if wall > 0 else 0
        atomic_write(os.path.join(out, "progress.json"), json.dumps({
            "state": st, "step": state["step"], "total_steps": total, "t": state["step"] / STEPS_PER_SAMPLE * dt,
            "t_end": total / STEPS_PER_SAMPLE * dt, "mlups": rate * 1e-3, "steps_per_s": rate,
            "eta_s": (total - state["step"]) / rate if rate > 0 else 0, "wall_s": wall_before + wall,
            "core_seconds": core_before + wall, "cell_updates": state["step"] * 1000.0, "peak_rss_bytes": 1e7, "threads": 1,
            "message": msg}))

    def restart():
        rdir = os.path.join(out, "restart")
        os.makedirs(rdir, exist_ok=True)
        w = time.time() - t0
        atomic_write(os.path.join(rdir, f"restart_{state['step']}.h5"),
                     f"step={state['step']}\nwall={wall_before + w}\ncore={core_before + w}\n")
        files = sorted(os.listdir(rdir), key=lambda f: int(f.split("_")[1].split(".")[0]) if f.endswith(".h5") else -1)
        for old in [f for f in files if f.endswith(".h5")][:-3]:
            os.remove(os.path.join(rdir, old))

    def on_term(sig, frame):
        restart()
        progress("interrupted", f"interrupted by signal {sig} at step {state['step']}")
        print(f"[slurry] interrupted at step {state['step']}, restart written", file=sys.stderr)
        sys.exit(5)

    signal.signal(signal.SIGTERM, on_term)
    signal.signal(signal.SIGINT, on_term)
    print(f"[slurry] {cmd} from step {start_step} to {total}", file=sys.stderr)
    rng = random.Random(seed * 1000003 + start_step)
    noise = [0.0] * 8
    a = 0.5
    last_prog = 0
    with open(series, "a") as f:
        while state["step"] < total:
            state["step"] += STEPS_PER_SAMPLE
            t = state["step"] / STEPS_PER_SAMPLE * dt
            if diverge and t >= 1.0:
                msg = f"diverged at step {state['step']}: max_u_lattice 0.31 > numerics.speed_guard 0.25"
                print(f"[slurry] error: {msg}", file=sys.stderr)
                progress("diverged", msg)
                return 3
            noise = [a * n + math.sqrt(1 - a * a) * rng.gauss(0, 1) for n in noise]
            trans = math.exp(-t / 0.3)
            us = mean_us + 0.05 * trans + 0.005 * noise[0]
            vals = [t, state["step"], us, us * 1.2 + 0.005 * noise[1], 0.1 + 0.005 * noise[2], 0.05 + 0.003 * noise[3],
                    0.05 + 0.003 * noise[4], 0.08 + 0.004 * noise[5], 0.04 + 0.002 * noise[6], 0.04 + 0.002 * noise[7],
                    0.0, -us, 0, 0, 0, 0, 1.0, 0.03, 0.001, 0]
            if tank:
                vals = [t, state["step"], 2.3 + 0.5 * trans + 0.05 * noise[0], 0.01 + 0.001 * noise[1], 1.0, 1.4,
                        min(1.0, 0.05 * t), 0.3 + 0.01 * t, 0.15, 0.02, 0.005]
            f.write(",".join(f"{v:.8g}" for v in vals) + "\n")
            f.flush()
            if state["step"] % restart_every == 0:
                restart()
            if time.time() - last_prog > 0.2:
                progress("running")
                last_prog = time.time()
            time.sleep(sleep)
    restart()
    progress("finished")
    print("[slurry] finished", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
