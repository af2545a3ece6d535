#!/usr/bin/env python3
"""The error catalogue: bad inputs to every strm command and file format, each run through the real
`strm` binary. Every one must exit 2 with exactly one line on stderr that names the problem (a key
word is checked), without a crash or a hang, and without writing or overwriting any file.

usage: error_catalogue.py STRM_BINARY [--print]   (--print lists input -> message)
"""
import hashlib
import json
import os
import subprocess
import sys
import tempfile

STRM = os.path.abspath(sys.argv[1])
PRINT = "--print" in sys.argv


def demos(frames=None, **top):
    """A small valid demonstrations file (2-D point robot, one landmark), as a dict."""
    qs = frames or [[0.0, 0.0], [0.5, 0.1], [1.0, 0.2], [1.5, 0.3]]
    d1 = {"landmarks": [[1.0, 1.0]], "configurations": qs}
    d2 = {"landmarks": [[1.0, 1.0]], "configurations": [qs[0], [0.4, 0.2]] + qs[2:]}
    j = {"format": "strm-demos", "version": 1, "robot": "point", "dt": 0.1, "config_dim": 2,
         "point_dim": 2, "features": {"config": True, "landmarks": [0]},
         "demonstrations": [d1, d2]}
    j.update(top)
    for d in j["demonstrations"]:
        d["points"] = d["configurations"]
    return j


def spec(**over):
    j = {"scenario": "nav2d", "seeds": [1], "variants": ["full"]}
    j.update(over)
    return j


def params(**p):
    return spec(params=p)


# (name, files {name: text or dict}, argv (after "strm"), key word of the message)
CASES = []


def case(name, argv, word, files=None):
    CASES.append((name, files or {}, argv, word))


def spec_case(name, body, word):
    text = body if isinstance(body, str) else json.dumps(body)
    case("spec: " + name, ["sweep", "s.json", "--output", "out", "--quiet"], word, {"s.json": text})


spec_case("not JSON", "{", "invalid JSON")
spec_case("top level is an array", "[]", "expected a JSON object")
spec_case("unknown field", spec(bogus=1), "unknown field 'bogus'")
spec_case("no scenario", {"seeds": [1], "variants": ["full"]}, "missing field 'scenario'")
spec_case("unknown scenario", spec(scenario="mars"), "mars")
spec_case("report seed_set on development seeds", spec(seed_set="report"), "needs every seed >= 100000")
spec_case("development seed_set on report seeds", spec(seeds=[100000], seed_set="development"),
          "needs every seed < 1000")
spec_case("unknown seed_set", spec(seed_set="tuning"), "seed_set")
spec_case("nav2d placement for baxter", spec(scenario="baxter", params={"placement": "paper"}),
          "applies to the nav2d family only")
spec_case("unknown placement", params(placement="dense"), "paper | clear-loop")
spec_case("seeds a string", spec(seeds="1"), "seeds")
spec_case("a seed twice", spec(seeds=[1, 1]), "twice")
spec_case("seed 2^63", '{"scenario": "nav2d", "seeds": [9223372036854775808], "variants": ["full"]}',
          "seeds[0]: must be an integer")
spec_case("seed -1", spec(seeds=[-1]), "seeds[0]: must be an integer")
spec_case("seed 2.5", spec(seeds=[2.5]), "seeds[0]: must be an integer")
spec_case("seeds.count 0", spec(seeds={"first": 1, "count": 0}), "seeds.count")
spec_case("seeds.count 1e300", '{"scenario": "nav2d", "seeds": {"first": 1, "count": 1e300}, '
          '"variants": ["full"]}', "seeds.count")
spec_case("seeds.first + count overflows", spec(seeds={"first": 2**53 - 1, "count": 2}),
          "exceeds the largest seed")
spec_case("no variants", spec(variants=[]), "variants")
spec_case("unknown variant", spec(variants=["fastest"]), "unknown variant 'fastest'")
spec_case("unknown search policy", spec(variants=[{"name": "x", "search": "fastest"}]), "unknown search")
spec_case("variant object without a name", spec(variants=[{"search": "dijkstra"}]),
          "missing field 'name'")
spec_case("variant name with a line break", spec(variants=[{"name": "a\nb"}]), "line breaks")
spec_case("variant name repeated", spec(variants=["full", {"name": "full"}]), "repeats")
spec_case("n0 2^32 + 100", params(n0=2**32 + 100), "params.n0: must be an integer")
spec_case("n0 1e9", params(n0=1e9), "params.n0: must be an integer")
spec_case("n0 above max_vertices", params(n0=6000), "exceeds max_vertices")
spec_case("slowdown under the real clock", params(clock="real", slowdown=4), "scaled clock")
spec_case("k negative", params(k=-1), "params.k")
spec_case("states 2.5", params(states=2.5), "params.states")
spec_case("states 2^32 + 2", params(states=2**32 + 2), "params.states")
spec_case("eps 0", params(eps=0), "params.eps")
spec_case("clock unknown", params(clock="slow"), "params.clock")
spec_case("guide_vertices a string", params(guide_vertices="yes"), "guide_vertices")
spec_case("quadrature_points 33", params(quadrature_points=33), "quadrature_points")
spec_case("unknown parameter", params(bogus=1), "unknown field 'bogus'")
spec_case("unknown landmark motion", params(landmark_motion="teleport"), "constant-velocity")
spec_case("negative landmark speed", params(landmark_motion="sinusoid", landmark_speed=-0.1),
          "params.landmark_speed")
spec_case("landmark speed of a jump", params(landmark_speed=0.5), "moving landmark")
spec_case("negative sensor noise", params(sensor_noise=-0.01), "params.sensor_noise")
spec_case("occlusion rate above 1", params(occlusion_rate=1.5), "params.occlusion_rate")
spec_case("occlusion rate below 0", params(occlusion_rate=-0.2), "params.occlusion_rate")
spec_case("occlusion interval 0 s", params(occlusion_s=0), "params.occlusion_s")
spec_case("negative reading period", params(reading_period_ms=-5), "params.reading_period_ms")
spec_case("unknown prediction", spec(variants=[{"name": "p", "prediction": "psychic"}]),
          "none, kalman, oracle")
spec_case("unknown revalidation", spec(variants=[{"name": "r", "revalidation": "psychic"}]),
          "static, all, lazy, cell-map")
spec_case("negative moving obstacles", params(moving_obstacles=-1), "params.moving_obstacles")
spec_case("negative obstacle speed", params(moving_obstacles=2, obstacle_speed=-0.3),
          "params.obstacle_speed")
spec_case("unknown obstacle motion", params(moving_obstacles=2, obstacle_motion="teleport"),
          "crossing")
spec_case("obstacle motion jump", params(moving_obstacles=2, obstacle_motion="jump"),
          "obstacle_motion jump")
spec_case("obstacle speed without obstacles", params(obstacle_speed=0.5), "moving_obstacles")
spec_case("cell size 0", params(cell_size=0), "params.cell_size")
spec_case("obstacle tolerance above the margin",
          params(moving_obstacles=2, obstacle_margin=0.05, obstacle_tolerance=0.1),
          "obstacle_tolerance")
spec_case("product graph beyond 32-bit ids", params(max_vertices=10000000, states=10000), "32-bit")
spec_case("demo_seed 1e300", '{"scenario": "nav2d", "seeds": [1], "variants": ["full"], '
          '"demo_seed": 1e300}', "demo_seed")
spec_case("duplicate key", '{"scenario": "nav2d", "seeds": [1], "seeds": [2], "variants": ["full"]}',
          "duplicate key 'seeds'")
spec_case("sweep.n0 repeated", spec(sweep={"n0": [500, 500]}), "listed twice")
spec_case("sweep.n0 empty", spec(sweep={"n0": []}), "sweep.n0")
spec_case("sweep.n0 above max_vertices", spec(sweep={"n0": [500, 6000]}), "exceeds max_vertices")
spec_case("sweep: unknown axis", spec(sweep={"landmark_sped": [0.2]}), "unknown axis 'landmark_sped'")
spec_case("sweep: a parameter axis's bad value", spec(sweep={"sensor_noise": [0, -0.1]}),
          "sweep.sensor_noise[1]")
spec_case("sweep: a point that breaks a rule between parameters",
          spec(sweep={"max_vertices": [4000, 100]}), "at max_vertices=100")
spec_case("number 1e999", '{"scenario": "nav2d", "seeds": [1e999], "variants": ["full"]}',
          "invalid JSON")
case("spec: a folder", ["sweep", "adir", "--output", "out"], "is a folder", {"adir/": None})
case("spec: missing file", ["sweep", "nope.json", "--output", "out"], "cannot open")
case("reproduce: second spec malformed", ["reproduce", "--specs", "specs", "--output", "runs"],
     "quick-fig9.json", {"specs/quick-nav2d.json": spec(name="q", seeds=[100000]),
                         "specs/quick-fig9.json": params(n0=-3)})
case("reproduce: a spec on development seeds", ["reproduce", "--specs", "specs", "--output", "runs"],
     "report seeds only", {"specs/quick-nav2d.json": spec(name="q"),
                           "specs/quick-fig9.json": spec(name="r", seeds=[100000])})


def demo_case(name, body, word, extra=()):
    text = body if isinstance(body, str) else json.dumps(body)
    case("demos: " + name, ["learn", "--demos", "d.json", "--out", "m.json", "--states", "2"]
         + list(extra), word, {"d.json": text})


demo_case("wrong format", demos(format="other"), "format")
demo_case("config_dim 2^32 + 2", demos(config_dim=2**32 + 2), "config_dim: must be an integer")
demo_case("config_dim 2.5", demos(config_dim=2.5), "config_dim: must be an integer")
demo_case("version 2^64", demos(version=2**64), "version")
d = demos(); d["demonstrations"] = d["demonstrations"][:1]
demo_case("one demonstration", d, "at least two")
d = demos(); d["demonstrations"][1]["configurations"] = [[0.5, 0.5]] * 4
d["demonstrations"][1]["points"] = [[0.5, 0.5]] * 4
demo_case("a demonstration that never moves", d, "never moves")
d = demos(); d["demonstrations"][0]["configurations"][2] = [1.0, 2.0, 3.0]
demo_case("a frame of the wrong dimension", d, "configurations[2]")
demo_case("negative landmark index", demos(features={"config": True, "landmarks": [-1]}),
          "landmarks[0]")
demo_case("duplicate key", json.dumps(demos()).replace('"dt": 0.1', '"dt": 0.1, "dt": 0.2'),
          "duplicate key 'dt'")
demo_case("infinite number", json.dumps(demos()).replace('"dt": 0.1', '"dt": 1e999'), "invalid JSON")
case("demos: fewer frames than states", ["learn", "--demos", "d.json", "--out", "m.json",
     "--states", "10"], "frames", {"d.json": demos()})
case("demos: a folder", ["learn", "--demos", "adir", "--out", "m.json"], "is a folder", {"adir/": None})
case("demos: empty file", ["learn", "--demos", "e.json", "--out", "m.json"], "invalid JSON",
     {"e.json": ""})


def model_case(name, mutate, word):
    case("task model: " + name, ["run", "--model", "m.json", "--clock", "fixed", "--time-cap", "1"],
         word, {"m.json": ("MODEL", mutate)})


def set_stay(m): m["states"][0]["stay"] = 1.5
def not_pd(m): m["states"][0]["covariance"] = [[1.0, 2.0, 0, 0], [2.0, 1.0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
def states_obj(m): m["states"] = {"a": 1}
def point_dim(m): m["point_dim"] = 2**32 + 2
def fmt(m): m["format"] = "strm-demos"
def dup(m): return json.dumps(m).replace('"version": 1', '"version": 1, "version": 1')

model_case("stay 1.5", set_stay, "stay")
model_case("covariance not positive definite", not_pd, "positive definite")
model_case("states not an array", states_obj, "states")
model_case("point_dim 2^32 + 2", point_dim, "point_dim: must be an integer")
model_case("wrong format", fmt, "format")
model_case("duplicate key", dup, "duplicate key 'version'")
case("task model: another robot's model", ["run", "--scenario", "baxter", "--model", "m.json",
     "--clock", "fixed", "--time-cap", "1"], "dimension", {"m.json": ("MODEL", None)})

for name, argv, word in [
    ("--n0 4294967298", ["run", "--n0", "4294967298"], "--n0: must be an integer"),
    ("--states 4294967298", ["run", "--states", "4294967298"], "--states: must be an integer"),
    ("--seed 2^63", ["run", "--seed", "9223372036854775808"], "--seed: must be an integer"),
    ("--seed -1", ["run", "--seed", "-1"], "--seed"),
    ("--k 2.5", ["run", "--k", "2.5"], "--k: must be an integer"),
    ("--eps nan", ["run", "--eps", "nan"], "--eps"),
    ("--deadline-ms 0", ["run", "--deadline-ms", "0"], "--deadline-ms"),
    ("--clock slow", ["run", "--clock", "slow"], "--clock"),
    ("--landmark-speed -1", ["run", "--landmark-motion", "sinusoid", "--landmark-speed", "-1"],
     "--landmark-speed"),
    ("--landmark-motion teleport", ["run", "--landmark-motion", "teleport"], "--landmark-motion"),
    ("--sensor-noise -1", ["run", "--sensor-noise", "-1"], "--sensor-noise"),
    ("--occlusion-rate 2", ["run", "--occlusion-rate", "2"], "--occlusion-rate"),
    ("--prediction psychic", ["run", "--prediction", "psychic"], "prediction"),
    ("--revalidation psychic", ["run", "--revalidation", "psychic"], "revalidation"),
    ("--moving-obstacles -1", ["run", "--moving-obstacles", "-1"], "--moving-obstacles"),
    ("--obstacle-speed -1", ["run", "--moving-obstacles", "2", "--obstacle-speed", "-1"],
     "--obstacle-speed"),
    ("--obstacle-motion teleport", ["run", "--moving-obstacles", "2", "--obstacle-motion",
                                    "teleport"], "--obstacle-motion"),
    ("baxter hands that do not cross", ["run", "--scenario", "baxter", "--moving-obstacles", "1"],
     "crossing"),
    ("--guide-vertices maybe", ["run", "--guide-vertices", "maybe"], "--guide-vertices"),
    ("--max-vertices below n0", ["run", "--max-vertices", "100"], "exceeds max_vertices"),
    ("--slowdown without the scaled clock", ["run", "--slowdown", "4"], "scaled clock"),
    ("--connect-k without knearest", ["run", "--connect-k", "40"], "knearest"),
    ("unknown flag", ["run", "--bogus", "1"], "unknown option '--bogus'"),
    ("flag without a value", ["run", "--n0"], "needs a value"),
    ("flag given twice", ["run", "--n0", "5", "--n0", "6"], "given twice"),
    ("unknown variant", ["run", "--variant", "fastest"], "unknown variant 'fastest'"),
    ("unknown search override", ["run", "--search", "fastest"], "unknown search"),
    ("unknown scenario", ["run", "--scenario", "moon"], "moon"),
    ("unknown command", ["frobnicate"], "unknown command"),
    ("learn: both --demos and --task", ["learn", "--demos", "a", "--task", "nav2d", "--out", "m.json"],
     "exactly one"),
    ("learn: --demo-seed 1e300", ["learn", "--task", "nav2d", "--demo-seed", "1e300", "--out", "m.json"],
     "--demo-seed"),
    ("baseline: --ompl-seed 0", ["baseline", "--ompl-seed", "0", "--out", "b.csv"], "--ompl-seed"),
    ("baseline: --seeds 1,2.5", ["baseline", "--seeds", "1,2.5", "--out", "b.csv"], "--seeds"),
    ("baseline: bad trial flag", ["baseline", "--n0", "-1", "--out", "b.csv"], "--n0"),
    ("baseline: --ompl-runs 0", ["baseline", "--ompl-runs", "0", "--ompl-log", "x.log"],
     "--ompl-runs"),
    ("baseline: --ompl-runs without --ompl-log", ["baseline", "--ompl-runs", "2"],
     "needs --ompl-log"),
    ("baseline: --ompl-log, several seeds, no {seed}", ["baseline", "--seeds", "1,2",
     "--ompl-log", "x.log"], "{seed}"),
    ("plan: --samples -1", ["plan", "--samples", "-1"], "--samples"),
    ("plan: --goal-vertex 2^40", ["plan", "--goal-vertex", str(2**40)], "--goal-vertex"),
    ("fk: --q of 2 numbers", ["fk", "--q", "1,2"], "7 joint angles"),
    ("fk: --q not numbers", ["fk", "--q", "a,b,c,d,e,f,g"], "not a finite number"),
    ("fk: --q nan", ["fk", "--q", "nan,0,0,0,0,0,0"], "not a finite number"),
    ("fk: --q outside the limits", ["fk", "--q", "9,0,0,0,0,0,0"], "outside its limits"),
    ("fk: --q empty entry", ["fk", "--q", "0,,0,0,0,0,0"], "not a finite number"),
]:
    case("flags: " + name, argv, word)

case("flags: sweep --max-trials -5", ["sweep", "s.json", "--output", "out", "--max-trials", "-5"],
     "--max-trials", {"s.json": spec()})

for name, argv, word, files in [
    ("learn --out a folder", ["learn", "--demos", "d.json", "--states", "2", "--out", "adir"],
     "is a folder", {"d.json": demos(), "adir/": None}),
    ("learn --out in a missing folder", ["learn", "--demos", "d.json", "--states", "2", "--out",
     "no/such/m.json"], "does not exist", {"d.json": demos()}),
    ("learn --save-demos a folder (and --out fine)", ["learn", "--demos", "d.json", "--states", "2",
     "--out", "m.json", "--save-demos", "adir"], "is a folder", {"d.json": demos(), "adir/": None}),
    ("learn --out = --save-demos", ["learn", "--demos", "d.json", "--states", "2", "--out", "x.json",
     "--save-demos", "x.json"], "same file", {"d.json": demos()}),
    ("learn --out under a regular file", ["learn", "--demos", "d.json", "--states", "2", "--out",
     "d.json/m.json"], "does not exist", {"d.json": demos()}),
    ("run --trace a folder", ["run", "--trace", "adir", "--clock", "fixed"], "is a folder",
     {"adir/": None}),
    ("run --trace, the trial refuses its settings (no trace left behind)",
     ["run", "--trace", "t.csv", "--clock", "fixed", "--gamma", "5e-324"], "not positive definite",
     {}),
    ("baseline --out a folder", ["baseline", "--out", "adir"], "is a folder", {"adir/": None}),
    ("baseline --ompl-log in a missing folder", ["baseline", "--seed", "1", "--out", "b.csv",
     "--ompl-log", "no/such/x.log"], "--ompl-log no/such/x.log: folder 'no/such' does not exist", {}),
    ("baseline --ompl-log a folder", ["baseline", "--seed", "1", "--ompl-log", "adir"], "is a folder",
     {"adir/": None}),
    ("baseline --ompl-log under a regular file", ["baseline", "--seed", "1", "--ompl-log",
     "f.txt/x.log"],
     "does not exist", {"f.txt": "keep"}),
    ("baseline --ompl-log = --out", ["baseline", "--seed", "1", "--out", "b.log",
     "--ompl-log", "b.log"],
     "same file", {}),
    ("plan --dump-graph a regular file", ["plan", "--dump-graph", "f.txt"], "is a file",
     {"f.txt": "keep"}),
    ("sweep --output under a regular file", ["sweep", "s.json", "--output", "f.txt/run", "--quiet"],
     "f.txt", {"s.json": spec(), "f.txt": "keep"}),
]:
    case("output: " + name, argv, word, files)


# strm db: a small run folder as strm writes one (its meta.json, trials.csv and cycles.csv).
def run_folder(name="run", trials="schema_version,variant,seed\n3,full,1\n",
               cycles="schema_version,variant,seed,cycle\n3,full,1,0\n", meta=None):
    files = {name + "/meta.json": json.dumps(meta or {"fingerprint": {"schema_version": 3},
                                                       "spec": {"name": name}})}
    if trials is not None:
        files[name + "/trials.csv"] = trials
    if cycles is not None:
        files[name + "/cycles.csv"] = cycles
    return files


for name, argv, word, files in [
    ("no run folder", ["db", "o.sqlite"], "missing OUT.sqlite RUN_FOLDER", {}),
    ("a folder that is not a run folder", ["db", "o.sqlite", "adir"], "no meta.json", {"adir/": None}),
    ("a run folder that does not exist", ["db", "o.sqlite", "nope"], "not a folder", {}),
    ("OUT is a folder", ["db", "adir", "run"], "a folder, not a database file",
     dict(run_folder(), **{"adir/": None})),
    ("OUT is not a SQLite file", ["db", "o.sqlite", "run"], "not a database",
     dict(run_folder(), **{"o.sqlite": "a text file, not a database\n" * 40})),
    ("the same folder twice (nothing is added)", ["db", "o.sqlite", "run", "run"], "already in o.sqlite",
     run_folder()),
    ("no cycles.csv", ["db", "o.sqlite", "run"], "neither cycles.csv nor cycles.csv.gz",
     run_folder(cycles=None)),
    ("no trials.csv", ["db", "o.sqlite", "run"], "trials.csv: missing", run_folder(trials=None)),
    ("meta.json without a fingerprint", ["db", "o.sqlite", "run"], "no fingerprint",
     run_folder(meta={"spec": {}})),
    ("a row with a cell too many", ["db", "o.sqlite", "run"], "line 3: 4 cells, the header has 3",
     run_folder(trials="schema_version,variant,seed\n3,full,1\n3,full,2,9\n")),
    ("a column name that is not a name", ["db", "o.sqlite", "run"], "column name 'plan cost'",
     run_folder(cycles="schema_version,plan cost\n3,1\n")),
]:
    case("db: " + name, argv, word, files)


# Task model kinds (docs/models.md): a file's kind, a TP-GMM file's frames and spreads, the model
# and demonstrations settings.
def kind_unknown(m): m["kind"] = "gmr"
def kind_number(m): m["kind"] = 3


def as_tp_gmm(m):
    """The HMM file m rewritten as a TP-GMM over the same features (world and landmark 0)."""
    m["kind"] = "tp-gmm"
    m["frames"] = ["world", "landmark 0"]
    for st in m["states"]:
        mu, cov = st.pop("mean"), st.pop("covariance")
        st["frames"] = [{"mean": mu[:2], "covariance": [r[:2] for r in cov[:2]]},
                        {"mean": mu[2:], "covariance": [r[2:] for r in cov[2:]]}]


def tp_no_frames(m):
    as_tp_gmm(m)
    del m["states"][0]["frames"]


def tp_one_frame(m):
    as_tp_gmm(m)
    m["states"][0]["frames"] = m["states"][0]["frames"][:1]


def tp_some_spreads(m):
    as_tp_gmm(m)
    m["states"][0]["frames"][0]["spread"] = [[1e-6, 0.0], [0.0, 1e-6]]


def tp_spread_too_wide(m):
    as_tp_gmm(m)
    for st in m["states"]:
        for fr in st["frames"]:
            fr["spread"] = [[1e3, 0.0], [0.0, 1e3]]


def tp_point_is_config_text(m):
    as_tp_gmm(m)
    m["point_is_config"] = "yes"


model_case("unknown kind", kind_unknown, "unknown model kind 'gmr'")
model_case("kind not a string", kind_number, "kind")
model_case("tp-gmm: a state without frames", tp_no_frames, "frames")
model_case("tp-gmm: one frame of two", tp_one_frame, "frames must be an array of 2")
model_case("tp-gmm: a spread on one frame only", tp_some_spreads, "spread")
model_case("tp-gmm: spread wider than the covariance", tp_spread_too_wide, "exceeds")
model_case("tp-gmm: point_is_config not a boolean", tp_point_is_config_text, "point_is_config")
case("learn: unknown --model", ["learn", "--demos", "d.json", "--out",
     "m.json", "--model", "gmr"], "--model", {"d.json": demos()})
case("run: unknown --task-model", ["run", "--task-model", "gmr"], "--task-model")
case("run: --demonstrations 20000", ["run", "--demonstrations", "20000"], "--demonstrations")
case("run: --demonstrations -1", ["run", "--demonstrations", "-1"], "--demonstrations")
case("learn: more demonstrations than the file holds", ["learn", "--demos", "d.json", "--out",
     "m.json", "--demonstrations", "5"], "holds 2", {"d.json": demos()})
spec_case("model unknown", params(model="gmr"), "gmr")
spec_case("demonstrations 2.5", params(demonstrations=2.5), "demonstrations")
spec_case("sweep over an unknown model", spec(sweep={"model": ["hmm", "gmr"]}), "gmr")
# The model as a variant's field (docs/specs.md): read as params.model is; "base" names a variant.
spec_case("variant object: unknown model", spec(variants=[{"name": "x", "model": "gmr"}]),
          "variants[0].model: must be one of hmm | tp-gmm")
spec_case("variant object: model not a string", spec(variants=[{"name": "x", "model": 1}]),
          "variants[0].model")
spec_case("variant object: unknown base", spec(variants=[{"name": "x", "base": "fastest"}]),
          "variants[0].base: unknown variant 'fastest'")
spec_case("variant object: base not a string", spec(variants=[{"name": "x", "base": ["fast"]}]),
          "variants[0].base: expected a string")
case("run: --model FILE of another kind than --task-model", ["run", "--model", "m.json",
     "--task-model", "tp-gmm", "--clock", "fixed", "--time-cap", "1"], "holds a model of kind hmm",
     {"m.json": ("MODEL", None)})
case("run: --extrapolation-margin 3", ["run", "--extrapolation-margin", "3"], "--extrapolation-margin")
case("run: --extrapolation-margin on baxter", ["run", "--scenario", "baxter",
     "--extrapolation-margin", "0.5"], "nav2d family only")


def snapshot(root):
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for d in dirnames:
            out[os.path.relpath(os.path.join(dirpath, d), root) + "/"] = ""
        for f in filenames:
            p = os.path.join(dirpath, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, root)] = hashlib.sha256(fh.read()).hexdigest()
    return out


def main():
    failures = []
    with tempfile.TemporaryDirectory() as base:
        # A valid task model for the 2-D point robot (nav2d's dimensions), learned once.
        seed_dir = os.path.join(base, "seed")
        os.makedirs(seed_dir)
        with open(os.path.join(seed_dir, "d.json"), "w") as fh:
            json.dump(demos(), fh)
        subprocess.run([STRM, "learn", "--demos", "d.json", "--states", "2", "--out", "m.json"],
                       cwd=seed_dir, check=True, capture_output=True, timeout=60)
        with open(os.path.join(seed_dir, "m.json")) as fh:
            model = json.load(fh)
        for i, (name, files, argv, word) in enumerate(CASES):
            cwd = os.path.join(base, "case%03d" % i)
            os.makedirs(cwd)
            for fname, body in files.items():
                path = os.path.join(cwd, fname)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                if fname.endswith("/"):
                    continue
                if isinstance(body, tuple):  # a model, mutated
                    m = json.loads(json.dumps(model))
                    r = body[1](m) if body[1] else None
                    body = r if isinstance(r, str) else m
                with open(path, "w") as fh:
                    fh.write(body if isinstance(body, str) else json.dumps(body))
            before = snapshot(cwd)
            try:
                p = subprocess.run([STRM] + argv, cwd=cwd, capture_output=True, text=True, timeout=120)
                rc, err = p.returncode, p.stderr
            except subprocess.TimeoutExpired:
                rc, err = "timeout", ""
            after = snapshot(cwd)
            problems = []
            if rc != 2:
                problems.append("exit %s" % rc)
            if err.count("\n") != 1 or not err.endswith("\n"):
                problems.append("%d lines on stderr" % err.count("\n"))
            if word not in err:
                problems.append("no '%s' in the message" % word)
            if err.count("strm") > 1 and "strm: strm" in err:
                problems.append("prefix repeated")
            if before != after:
                changed = sorted(set(before.items()) ^ set(after.items()))
                problems.append("files changed: %s" % sorted({k for k, _ in changed}))
            line = err.strip()
            if PRINT:
                print("%-55s -> %s" % (name, line))
            if problems:
                failures.append("%s: %s (stderr: %r)" % (name, "; ".join(problems), err))
    print("error catalogue: %d inputs, %d failed" % (len(CASES), len(failures)))
    for f in failures:
        print("FAIL " + f)
    return 1 if failures or len(CASES) < 60 else 0


if __name__ == "__main__":
    sys.exit(main())
