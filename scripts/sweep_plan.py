#!/usr/bin/env python3
"""Plan a design sweep: a sweep spec (TOML, docs/sweeps.md) -> a Makefile fragment and an index.

Each variant is a set of `--set` overrides of the base pipeline's input files. A stage's output
lives in a directory named by a stable hash of exactly the overrides that reach that stage's
inputs, so variants share what they do not change: a crank-speed sweep runs fea once per body and
sim + recover per speed; a section sweep reruns fea, sim and recover. Which stages a parameter
invalidates follows from the input file it overrides, not from a list.

  /usr/bin/python3 scripts/sweep_plan.py pipelines/sweeps/fourbar_speed.toml -o runs/sweeps/fourbar_speed
  make -f Makefile.pipeline sweep SWEEP=pipelines/sweeps/fourbar_speed.toml [-j2] [LAUNCH="srun -N1 -n1 --exclusive"]

Writes DIR/sweep.mk (the rules), DIR/index.csv (variant name -> parameter values) and
DIR/index.json (what the aggregator needs). Python 3.11 standard library only.
"""
import argparse
import hashlib
import itertools
import json
import os
import random
import shlex
import sys
import tomllib

# The base pipelines: their input files, by role. Bodies: flexible bodies with a model file (fea
# runs per body); scene: sim; points: recover. The stage commands mirror Makefile.pipeline.
PIPELINES = {
    "fourbar": {
        "bodies": {"coupler": "pipelines/fourbar/coupler.toml", "follower": "pipelines/fourbar/follower.toml"},
        "scene": "pipelines/fourbar/scene.toml",
        "points": "pipelines/fourbar/points.toml",
        # The rigid-link trajectory of the same scene gives QSR (Makefile.pipeline FOURBAR_RIGID_SET).
        "rigid_set": ["bodies.coupler.type=rigid", "bodies.follower.type=rigid"],
    },
    "beam": {
        "bodies": {"beam": "pipelines/beam/beam.toml"},
        "scene": "pipelines/beam/scenes/harm1p5_damped.toml",
        "points": "pipelines/beam/points.toml",
        "rigid_set": None,  # a ground-fixed flexible beam has no rigid counterpart
    },
}


class SpecError(Exception):
    pass


def stable_hash(obj):
    return hashlib.sha1(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:10]


def toml_value(v):
    """The TOML text of a parameter value, as --set takes it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise SpecError(f"value {v!r}: numbers, strings, booleans and arrays of them only")


def parameter_values(p, where, samples, rng):
    kinds = [k for k in ("values", "range", "latin") if k in p]
    if len(kinds) != 1:
        raise SpecError(f"{where}: give exactly one of values, range, latin (got {kinds or 'none'})")
    kind = kinds[0]
    if kind == "values":
        if not isinstance(p["values"], list) or not p["values"]:
            raise SpecError(f"{where}.values: a non-empty array")
        return kind, list(p["values"])
    spec = p[kind]
    for key in ("from", "to"):
        if not isinstance(spec.get(key), (int, float)):
            raise SpecError(f"{where}.{kind}.{key}: a number is required")
    lo, hi = float(spec["from"]), float(spec["to"])
    if kind == "range":
        n = spec.get("count")
        if not isinstance(n, int) or n < 1:
            raise SpecError(f"{where}.range.count: an integer >= 1 is required")
        return kind, [lo + (hi - lo) * k / (n - 1) if n > 1 else lo for k in range(n)]
    if samples is None:
        raise SpecError(f"{where}.latin: set [sweep] samples = N for a Latin hypercube")
    # One stratum per sample, a seeded uniform point inside it, strata shuffled per parameter.
    strata = list(range(samples))
    rng.shuffle(strata)
    return kind, [lo + (hi - lo) * (s + rng.random()) / samples for s in strata]


def load_spec(path):
    try:
        with open(path, "rb") as f:
            spec = tomllib.load(f)
    except OSError as e:
        raise SpecError(f"{path}: {e.strerror}")
    except tomllib.TOMLDecodeError as e:
        raise SpecError(f"{path}: {e}")
    known = {"sweep", "parameters", "outputs"}
    for key in spec:
        if key not in known:
            raise SpecError(f"{path}: unknown table '{key}' (expected {', '.join(sorted(known))})")
    sweep = spec.get("sweep")
    if not isinstance(sweep, dict):
        raise SpecError(f"{path}: a [sweep] table is required")
    for key in sweep:
        if key not in ("name", "base", "samples", "seed", "fixed"):
            raise SpecError(f"{path}: [sweep] unknown key '{key}'")
    base = sweep.get("base")
    if base not in PIPELINES:
        raise SpecError(f"{path}: [sweep] base = {base!r}: one of {', '.join(sorted(PIPELINES))}")
    return spec


def plan(spec_path, out_dir):
    spec = load_spec(spec_path)
    sweep = spec["sweep"]
    pipe = PIPELINES[sweep["base"]]
    inputs = dict(pipe["bodies"], scene=pipe["scene"], points=pipe["points"])
    samples = sweep.get("samples")
    if samples is not None and (not isinstance(samples, int) or samples < 1):
        raise SpecError(f"{spec_path}: [sweep] samples must be an integer >= 1")
    rng = random.Random(sweep.get("seed", 1))

    # Fixed overrides (every variant): [sweep] fixed = ["scene:time.t_end_cycles=1", ...].
    fixed = {}
    for text in sweep.get("fixed", []):
        if ":" not in text or "=" not in text:
            raise SpecError(f"{spec_path}: [sweep] fixed: '{text}' is not INPUT:PATH=VALUE")
        role, assignment = text.split(":", 1)
        if role not in inputs:
            raise SpecError(f"{spec_path}: [sweep] fixed: input '{role}' is not one of {', '.join(inputs)}")
        fixed.setdefault(role, []).append(assignment)

    grid, latin = [], []
    params = spec.get("parameters", [])
    if not params:
        raise SpecError(f"{spec_path}: no [[parameters]]")
    for i, p in enumerate(params, 1):
        where = f"{spec_path}: parameters.{i}"
        for key in p:
            if key not in ("input", "path", "name", "values", "range", "latin"):
                raise SpecError(f"{where}: unknown key '{key}'")
        if p.get("input") not in inputs:
            raise SpecError(f"{where}.input = {p.get('input')!r}: one of {', '.join(inputs)}")
        if not isinstance(p.get("path"), str) or not p["path"]:
            raise SpecError(f"{where}.path: the override path (docs/input-formats.md §1.1) is required")
        kind, values = parameter_values(p, where, samples, rng)
        entry = {"name": p.get("name", p["path"].split(".")[-1]), "input": p["input"], "path": p["path"],
                 "values": values}
        (latin if kind == "latin" else grid).append(entry)
    names = [e["name"] for e in grid + latin]
    if len(set(names)) != len(names):
        raise SpecError(f"{spec_path}: two parameters share a name ({names}); give each a `name`")

    # Variants: the grid's Cartesian product, times the Latin hypercube's samples.
    combos = list(itertools.product(*[e["values"] for e in grid])) if grid else [()]
    lhs = list(zip(*[e["values"] for e in latin])) if latin else [()]
    variants = []
    for g in combos:
        for l in lhs:
            values = dict(zip([e["name"] for e in grid], g))
            values.update(zip([e["name"] for e in latin], l))
            sets = {role: list(fixed.get(role, [])) for role in inputs}
            for e in grid + latin:
                sets[e["input"]].append(f"{e['path']}={toml_value(values[e['name']])}")
            variants.append({"values": values, "sets": sets})

    outputs = spec.get("outputs", {})
    for key in outputs:
        if key not in ("methods", "from_fraction"):
            raise SpecError(f"{spec_path}: [outputs] unknown key '{key}'")
    methods = outputs.get("methods", ["mam", "mdm"] + (["qsr"] if pipe["rigid_set"] else []))
    for m in methods:
        if m not in ("mam", "mdm", "qsr"):
            raise SpecError(f"{spec_path}: [outputs] methods: '{m}' is not mam, mdm or qsr")
    if "qsr" in methods and not pipe["rigid_set"]:
        raise SpecError(f"{spec_path}: [outputs] methods: qsr needs a base with rigid links (fourbar)")

    d = "$(SWEEP_DIR)"
    rules, index = [], []
    defined = set()

    def rule(target, deps, log, command):
        if target in defined:
            return
        defined.add(target)
        rules.append(f"{target}: {' '.join(deps)}\n\t@mkdir -p $(@D)\n\t$(SWEEP_RUN) {log} {command}\n")

    def set_args(items):
        return " ".join("--set " + shlex.quote(s) for s in items)

    for v in variants:
        fea = {}
        for body, model in pipe["bodies"].items():
            key = stable_hash({"body": body, "sets": v["sets"][body]})
            fdir = f"{d}/fea/{body}-{key}"
            fea[body] = fdir
            args = set_args(v["sets"][body])
            rule(f"{fdir}/modes.h5", [model, "$(FEA)"], f"{fdir}/modes.err",
                 f"$(LAUNCH) $(FEA) modes --model {model} {args} -o $@ $(QUIET)")
            rule(f"{fdir}/influence.h5", [model, f"{fdir}/modes.h5", "$(FEA)"], f"{fdir}/influence.err",
                 f"$(LAUNCH) $(FEA) influence --model {model} {args} --modes {fdir}/modes.h5 -o $@ $(QUIET)")
        modes_args = " ".join(f"--modes {b}={fea[b]}/modes.h5" for b in pipe["bodies"])
        modes_deps = [f"{fea[b]}/modes.h5" for b in pipe["bodies"]]
        infl_args = " ".join(f"--influence {fea[b]}/influence.h5" for b in pipe["bodies"])
        infl_deps = [f"{fea[b]}/influence.h5" for b in pipe["bodies"]]
        sim_key = stable_hash({"scene": v["sets"]["scene"], "fea": sorted(fea.values())})
        sdir = f"{d}/sim/{sim_key}"
        rule(f"{sdir}/trajectory.h5", [pipe["scene"], *modes_deps, "$(SIM)"], f"{sdir}/sim.err",
             f"$(LAUNCH) $(SIM) --scene {pipe['scene']} {set_args(v['sets']['scene'])} {modes_args} -o $@ $(QUIET)")
        name = "v-" + stable_hash(v["sets"])
        vdir = f"{d}/{name}"
        pts = set_args(v["sets"]["points"])
        linear = [m for m in methods if m != "qsr"]
        targets = []
        if linear:
            rule(f"{vdir}/stress.h5", [f"{sdir}/trajectory.h5", *infl_deps, pipe["points"], "$(RECOVER)"],
                 f"{vdir}/recover.err",
                 f"$(LAUNCH) $(RECOVER) --trajectory {sdir}/trajectory.h5 {infl_args} --points {pipe['points']} {pts} "
                 f"--methods {','.join(linear)} -o $@ $(QUIET)")
            targets.append(f"{vdir}/stress.h5")
        stages = {"fea": sorted(set(fea.values())), "sim": [sdir]}
        if "qsr" in methods:
            rdir = f"{d}/sim/{stable_hash({'scene': v['sets']['scene'], 'rigid': True, 'fea': sorted(fea.values())})}"
            rule(f"{rdir}/trajectory.h5", [pipe["scene"], *modes_deps, "$(SIM)"], f"{rdir}/sim.err",
                 f"$(LAUNCH) $(SIM) --scene {pipe['scene']} {set_args(v['sets']['scene'] + pipe['rigid_set'])} "
                 f"{modes_args} -o $@ $(QUIET)")
            rule(f"{vdir}/stress_qsr.h5", [f"{rdir}/trajectory.h5", *infl_deps, pipe["points"], "$(RECOVER)"],
                 f"{vdir}/recover_qsr.err",
                 f"$(LAUNCH) $(RECOVER) --trajectory {rdir}/trajectory.h5 {infl_args} --points {pipe['points']} {pts} "
                 f"--methods mam -o $@ $(QUIET)")
            targets.append(f"{vdir}/stress_qsr.h5")
            stages["sim"].append(rdir)
        index.append({"name": name, "values": v["values"], "sets": v["sets"], "dir": name,
                      "stages": {k: [s.replace(d + "/", "") for s in dirs] for k, dirs in stages.items()},
                      "outputs": [t.replace(d + "/", "") for t in targets]})

    os.makedirs(out_dir, exist_ok=True)
    all_targets = " ".join(f"{d}/{o}" for v in index for o in v["outputs"])
    mk = [f"# Generated by scripts/sweep_plan.py from {spec_path}: do not edit; rerun the planner.",
          f"# {len(index)} variants; stage outputs are named by a hash of the overrides that reach them.",
          f"SWEEP_VARIANT_OUTPUTS := {all_targets}", "", *rules]
    write_atomic(os.path.join(out_dir, "sweep.mk"), "\n".join(mk))
    param_names = [e["name"] for e in grid + latin]
    csv = ["variant," + ",".join(param_names)]
    for v in index:
        csv.append(v["name"] + "," + ",".join(format_value(v["values"][n]) for n in param_names))
    write_atomic(os.path.join(out_dir, "index.csv"), "\n".join(csv) + "\n")
    from_fraction = outputs.get("from_fraction", 0.0)
    if not isinstance(from_fraction, (int, float)) or not 0 <= from_fraction < 1:
        raise SpecError(f"{spec_path}: [outputs] from_fraction: a number in [0, 1) (the share of each history left out)")
    meta = {"spec": spec_path, "base": sweep["base"], "name": sweep.get("name", sweep["base"]),
            "parameters": param_names, "methods": methods, "from_fraction": from_fraction, "variants": index}
    write_atomic(os.path.join(out_dir, "index.json"), json.dumps(meta, indent=1, sort_keys=True) + "\n")
    return len(index)


def format_value(v):
    return repr(v) if isinstance(v, float) else str(v)


def write_atomic(path, text):
    tmp = f"{path}.partial-{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description="Plan a flexstress design sweep (docs/sweeps.md).")
    ap.add_argument("spec", help="sweep spec (TOML)")
    ap.add_argument("-o", "--output", required=True, help="sweep directory (gets sweep.mk, index.csv, index.json)")
    a = ap.parse_args()
    try:
        n = plan(a.spec, a.output)
    except SpecError as e:
        print(f"sweep_plan.py: error: {e}", file=sys.stderr)
        sys.exit(1)
    print(f"sweep_plan.py: {n} variants planned in {a.output}/sweep.mk", file=sys.stderr)


if __name__ == "__main__":
    main()
