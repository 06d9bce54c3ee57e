#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A campaign of chute series that survives sessions: runs each series stage by stage on the
local cores, chained by checkpoint, resumes after an interruption without redoing finished work,
and writes each result with its provenance as it finishes.

  cluster/campaign.py run LIST... [--jobs J] [--background] [--root ROOT] [--results DIR]
                                  [--bagnold BIN] [--series GLOB] [--stiffness K] [--dry-run]
  cluster/campaign.py status LIST... [--root ROOT] [--bagnold BIN] [--series GLOB]
  cluster/campaign.py stop [--root ROOT] [--no-wait]
  cluster/campaign.py merge RESULTS... [--into DIR] [--series GLOB] [--stiffness K] [--groups-of DIR]
  cluster/campaign.py sets LIST [--ed]

  LIST       a campaign list (TOML, or JSON for a Python older than 3.11): cluster/campaign/*.toml
  --root     where the runs go (default /work/campaign): ROOT/table2/<series>/<stage>/
  --results  where results land (default tests/regression/table2 of this checkout)
  --jobs J   at most J bagnold processes at once, 1 rank each (default 1)
  --background  detach (new session, stdin closed); the queue writes ROOT/campaign.pid and
             appends its log to ROOT/campaign.log; `stop` ends it
  --bagnold  the binary (default $BAGNOLD, else build/release/bagnold of this checkout)
  --series   only the series whose name matches GLOB (fnmatch); repeated: any of them, run in
             the order the lists give the series
  --stiffness  only the stages at stiffness K (a series' develop counts as its first K's);
             repeated: any of them. The cheap end of a list first: a queue that would otherwise
             spend hours on one series' 2e8 gives every series its 2e5 row, and a later run
             without it continues each series from where it stopped
  --dry-run  print what would be launched now, launch nothing
  status     each series' stages with their state, steps, CPU and verdicts; where a series stands
             in a relaxation, the segments left to the cap and their CPU at the cost measured at
             that stiffness, with its produce
  merge      RESULTS, a `run --results` folder (its series' json and its CSVs) or a CSV that a
             script of tests/regression/table2 made from a root, into DIR (default
             tests/regression/table2 of this checkout): for each (series, stiffness) RESULTS has,
             the committed rows of it are replaced by RESULTS' (cluster/results_merge.py), the
             other rows kept byte for byte; --series, --stiffness: only those series and
             stiffnesses (the json too: a series' whole folder of them, a stage's by its name);
             --groups-of DIR: only the (series, stiffness) groups the CSVs of the results folder
             DIR have rows of (a root's tables where its results landed: land.sh).
             Every file is made before any is written
  sets       the list's chute settings (`set`; --ed: `ed_run.set`) as `--set` arguments, one
             word a line, for the scripts that continue the campaign's runs
             (tests/regression/table2/*/*.sh: `mapfile -t sets < <(cluster/campaign.py sets LIST)`)
On a cluster, the queue runs as a chain of one-node jobs: cluster/slurm/campaign.sbatch (a relax
stage's next segment depends on the verdict of the last one, so a series cannot be a fixed
dependency chain of jobs; the queue is what the job chain continues).

A series is (family, e_n, theta), named <family>_e<e_n>_theta<theta>. Its stages, in order:
  develop            the first stiffness of the list from the pour, or, with develop.from =
                     "PATH" (relative to ROOT; {e} and {theta} the series'), from that run's
                     final state once it is finished ("waiting" until then): another list's
                     develop on a base n_x x n_z times smaller is repeated n_x x n_z times
                     (run.initial), so an 8000-sphere series starts from a developed 2000-sphere flow
  k<K>_relax01, 02…  K in the list's order: from the previous stage's final state (run.initial =
                     its checkpoint.h5: develop for the first K, the previous K's produce after),
                     one segment at a time, each a new run, until a segment's flow_state is one
                     of relax.accept (default "steady": the relative drifts of kinetic energy and
                     mass flux over the segment are not significant and bounded within 0.1) and,
                     with relax.drift_per_production = B, its drift rates are bounded for the
                     production: |slope| + 2 err <= B x segment / production length. Relaxation time = the sum of the
                     segments' lengths (the relaxation is known to within one segment). At
                     relax.cap without that verdict the stiffness is "not relaxed"; then
                     relax.not_relaxed = "produce" (default: go on, the row says relaxed=false)
                     or "stop" (the series ends there). A segment that is "arrested" (and not
                     accepted) ends the series: an arrested bed does not start again by itself.
  k<K>_produce       production from the last segment's state (4 blocks for the error bars)
  k<K>_relaxNN…,     after a produce whose chain verdict (below) is one of relax.again_after
  k<K>_produce02…    (default "accelerating", "decelerating": the flow is still on its way), at
                     most relax.tries (default 2) times in all: relax again from that produce's
                     state, the segments numbered on, to the same rule and cap, and produce
                     again; the last try is what the stiffness's row and its ED stage stand on
  k<K>_extend        after a last try whose chain verdict is one of relax.extend_after (default
                     "unknown": neither significant nor bounded, the chain too short to say), a
                     second production from its end, judged over the chain and both; a branch,
                     as ED is: the next stiffness still starts from the produce. Once done, the
                     stiffness's row and its ED stage stand on it
  k<K>_ed            (ed = true) the event-driven shear box at the produce's bulk phi
                     (bulk.phi.mean), the series' e_n, e_t = 1: only after a produce whose
                     chain verdict (below) is one of ed_run.accept (default "steady",
                     "slow drift");
                     it does not hold up the next stiffness. It has no checkpoint: an
                     interrupted one is run again.
  k<K>_ed_long_s<N>  (ed_run.long given) after a k<K>_ed whose verdict is one of
                     ed_run.long.after (default "drifting"), the same box with ed_run.long.set
                     added (e.g. ten times the collisions) and run.seed = N, for each N of
                     ed_run.long.seeds (default 1, 2): does the drift end steady or in
                     inelastic collapse, and what does a box that lasts say
Lengths in the list are in sqrt(d/g) and become steps with the scene's dt (`bagnold check`,
[resolved] dt): sample_every = round(sample/dt), steps = length/dt rounded to a multiple of
4 sample_every (the 4 blocks), checkpoint_every = round(checkpoint/dt); `steps` instead of `length` gives the
steps as they are. Every chute stage is `bagnold run SCENE --out DIR --set ...` (the list's
`set`, then the stage's run.* and output.checkpoint_every, then the stage's own `set`: the last
--set wins); a stage is done when cluster/slurm/run_state.py says so, and continues with
--restart DIR/checkpoint.h5 when it says resumable, so folders made by hand with the same
settings (develop.sh's) are taken over as they are. A folder that a bagnold process not started
by this queue has as --out is left alone ("running elsewhere", and it takes one of the J slots)
until that process ends; the queue waits for it.

The queue starts the ready stages of the series past their develop stage first, in the list's
order (whole k-series, what the limit k -> infinity is extrapolated from, land first), and the
develop stages in the slots left; a series advances one stage at a time, independent series and
ED stages run beside it up to J. SIGTERM or SIGINT to
the queue (what `stop` sends) is passed on as SIGTERM to every bagnold it runs, which writes its
checkpoint and exits 0; the queue waits for them and exits. Running `run` again continues: done
stages are not touched, resumable ones go on by --restart. A done chute stage whose summary
says it started from another state than the list now gives it (the list changed, e.g. a longer
relax cap put segments before it), or was made with other values of the settings its numbers
depend on (CHUTE_SETTINGS, ED_SETTINGS: e.g. a larger shear box), is "stale": never taken as
done nor run over; the series stops there and `run` exits 1 until the folder is moved aside. A
stage that exited non-zero is not started again by the same queue (status: failed, with the last
line of its run.log); the next `run` tries it once more, unless summary.json records a numerical
failure.

Every launch appends two lines (start, end) to ROOT/table2/<series>/campaign.jsonl: host, binary
and its sha256, argv, steps before and after, exit code, wall time, and CPU time (user + system,
from the child's rusage: os.wait4). A stage's wall and CPU times are the sums over its launches
(stages with launches not made by this tool, such as develop.sh's, are named in
"unmeasured_launches").

Results: when a produce or ed stage is done, DIR/<series>/<stage>.json (summary excerpt,
relaxation, provenance; for a produce also chain_drift: cluster/chain_drift.py over the relax
segments and the produce at that stiffness, less the first segment after a stiffness switch, in
chunks of relax.chain_chunk (default 12.5 sqrt(d/g)) and longer, with its verdict against the
tolerance relax.drift_per_production per production: steady, slow drift, accelerating,
decelerating or unknown; one window's flow_state overstates its significance, see
tests/regression/table2/verdict_noise.csv)
and one row of DIR/<family>.csv (produce), DIR/ed_matched.csv (ed) or DIR/ed_long.csv (one per
seed), replacing the row of the same series and stiffness (a later try's produce replaces the
earlier one's row; its json stays), in ed_long.csv the row of the same stage.
Two failures are results too, with a json and a row: a segment that arrested (the <family>.csv row
of its stiffness: flow_state arrested, time_at_stiffness, the bulk values with Q6) and an ED stage
that failed numerically (ed_matched.csv: flow_state inelastic_collapse or overlap, failure); see
tests/regression/table2/README.md for the columns. Raw snapshots and checkpoints are never
copied there.

Exit: 0 done or stopped, 1 some stage failed, 2 bad list or command line."""
import argparse
import datetime
import fcntl
import fnmatch
import hashlib
import json
import os
import signal
import socket
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKOUT = os.path.dirname(HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path[:0] = [HERE, os.path.join(HERE, "slurm")]
import box_row  # noqa: E402  (a shear box's columns)
import chain_drift  # noqa: E402  (steadiness over a chain of windows)
import collect  # noqa: E402  (flatten)
import results_merge  # noqa: E402  (rows merged by series and stiffness)
import run_state  # noqa: E402  (run_state, scene_keys)

HOST = socket.gethostname()
RUN_STATES = ("new", "resumable")


def now():
    return datetime.datetime.now(datetime.timezone.utc).astimezone().isoformat(timespec="seconds")


def fmt(value):
    """0.8 -> '0.8', 23 or 23.0 -> '23', '2e5' stays."""
    return value if isinstance(value, str) else "%g" % value


def as_float(text):
    """float(text), or None where it is not a number."""
    try:
        return float(text)
    except ValueError:
        return None


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


# The settings a finished stage's numbers depend on: a done stage whose summary.json has other
# values than the list now gives (a larger shear box, another phi, another bulk) is stale.
CHUTE_SETTINGS = ("particles.count", "box.base_x", "box.base_z", "contact.law", "contact.k_n", "contact.kt_over_kn",
                  "contact.gamma_t", "contact.mu", "chute.angle_deg", "chute.base_layers",
                  "chute.initial_temperature", "run.dt_factor", "run.sample_every", "diagnostics.bin_width",
                  "diagnostics.bulk", "resolved.gamma_n")
ED_SETTINGS = ("shear_box.phi", "shear_box.count", "shear_box.e_n", "shear_box.e_t", "shear_box.shear_rate",
               "shear_box.collisions_per_particle", "shear_box.equilibrate_collisions_per_particle", "run.seed")


def setting_value(text):
    """A value as `bagnold check` prints it (run_state.scene_keys' text): number, list or string."""
    text = text.split("  #")[0].strip().strip('"')
    try:
        return json.loads(text) if text.startswith("[") else float(text)
    except ValueError:
        return text


def same_setting(a, b):
    if isinstance(a, list) or isinstance(b, list):
        return isinstance(a, list) and isinstance(b, list) and len(a) == len(b) and all(map(same_setting, a, b))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= 1e-9 * max(abs(a), abs(b))
    return a == b


def changed_settings(keys, resolved, scene):
    """'key: run X, list Y' for each of `keys` on which a run's summary scene and the list's resolved
    scene differ. A key the run's summary lacks is skipped: its binary predates it, so it ran at
    the key's default, the behaviour before the key."""
    out = []
    for path in keys:
        table, key = path.split(".")
        if key not in scene.get(table, {}):
            continue
        ran = scene[table][key]
        listed = resolved.get(table, {}).get(key)
        wanted = None if listed is None else setting_value(listed)
        if wanted is None or not same_setting(ran, wanted):
            out.append(f"{path}: run {ran}, list {'absent' if wanted is None else wanted}")
    return out


def write_atomic(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


# --- the campaign list --------------------------------------------------------------------
def load_list(path):
    """The campaign list as a dict, paths made absolute (relative ones: to this checkout)."""
    with open(path, "rb") as f:
        data = f.read()
    if path.endswith(".json"):
        spec = json.loads(data)
    else:
        import tomllib  # Python >= 3.11; JSON lists work everywhere
        spec = tomllib.loads(data.decode())
    for key in ("family", "scene", "e_n", "theta", "stiffness", "develop", "relax", "produce"):
        if key not in spec:
            raise ValueError(f"{path}: no '{key}'")
    absolute = lambda p: p if os.path.isabs(p) else os.path.join(CHECKOUT, p)  # noqa: E731
    spec["scene"] = absolute(spec["scene"])
    if spec.get("ed"):
        spec.setdefault("ed_run", {})
        spec["ed_run"]["scene"] = absolute(spec["ed_run"].get("scene", "input/shear_box.toml"))
        spec["ed_run"].setdefault("accept", ["steady", "slow drift"])
        long = spec["ed_run"].get("long")
        if long is not None:
            long.setdefault("after", ["drifting"])
            long.setdefault("seeds", [1, 2])
            long.setdefault("set", [])
            if not long["seeds"] or not all(isinstance(x, int) and not isinstance(x, bool) and x > 0 for x in long["seeds"]):
                raise ValueError(f"{path}: ed_run.long.seeds is a list of whole numbers >= 1")
    relax = spec["relax"]
    relax.setdefault("accept", ["steady"])
    relax.setdefault("chain_chunk", 12.5)
    relax.setdefault("not_relaxed", "produce")
    relax.setdefault("again_after", ["accelerating", "decelerating"])
    relax.setdefault("tries", 2)
    relax.setdefault("extend_after", ["unknown"])
    if not isinstance(relax["tries"], int) or relax["tries"] < 1:
        raise ValueError(f"{path}: relax.tries is a whole number >= 1")
    if relax["not_relaxed"] not in ("produce", "stop"):
        raise ValueError(f"{path}: relax.not_relaxed is 'produce' or 'stop'")
    for name in ("develop", "relax", "produce"):
        stage = spec[name]
        if ("length" in stage) == ("steps" in stage) and name != "relax":
            raise ValueError(f"{path}: [{name}] needs exactly one of length, steps")
    if not isinstance(spec["develop"].get("from", ""), str):
        raise ValueError(f"{path}: develop.from is a path (relative to --root)")
    if "segment" not in relax or "cap" not in relax:
        raise ValueError(f"{path}: [relax] needs segment and cap")
    spec["path"] = os.path.abspath(path)
    return spec


class Series:
    def __init__(self, spec, e, theta):
        self.spec, self.e, self.theta = spec, e, theta
        self.family = spec["family"]
        self.name = f"{self.family}_e{fmt(e)}_theta{fmt(theta)}"
        self.stiffness = [fmt(k) for k in spec["stiffness"]]

    def scene(self, k):
        return self.spec["scene"].format(k=k, e=fmt(self.e), theta=fmt(self.theta))

    def develop_source(self, root):
        """The run folder develop.from names for this series, or None (develop from the pour)."""
        source = self.spec["develop"].get("from")
        return source and os.path.join(root, source.format(e=fmt(self.e), theta=fmt(self.theta)))


def all_series(lists, patterns):
    out = []
    for spec in lists:
        for e in spec["e_n"]:
            for theta in spec["theta"]:
                s = Series(spec, e, theta)
                if any(fnmatch.fnmatch(s.name, p) for p in patterns or ["*"]):
                    out.append(s)
    return out


# --- the campaign's view of the runs --------------------------------------------------------
class Stage:
    def __init__(self, series, name, kind, k, rank, scene, sets, out):
        self.series, self.name, self.kind, self.k, self.rank = series, name, kind, k, rank
        self.scene, self.sets, self.out = scene, sets, out
        self.state, self.steps, self.target, self.dt = "new", 0, 0, None
        self.summary, self.note, self.relax, self.source = None, "", None, None
        self.initial = None  # the checkpoint a chute stage starts from (run.initial)
        self.chain, self.chain_verdict = None, None  # a produce's chain_drift stats and verdict
        self.seed = None  # a longer shear box's run.seed (k<K>_ed_long_s<seed>)

    @property
    def key(self):
        return (self.series.name, self.name)

    def argv(self, bagnold):
        argv = [bagnold, "run", self.scene, "--out", self.out]
        for s in self.sets:
            argv += ["--set", s]
        if self.state == "resumable":
            argv += ["--restart", os.path.join(self.out, "checkpoint.h5")]
        return argv

    def checkpoint(self):
        return os.path.join(self.out, "checkpoint.h5")

    def progress(self):
        """A shear box counts collisions (its summary's, the production's), with no target."""
        return f"{self.steps} collisions" if self.kind == "ed" else f"{self.steps}/{self.target} steps"


class Campaign:
    def __init__(self, args, lists, writable):
        self.root, self.bagnold = os.path.abspath(args.root), os.path.abspath(args.bagnold)
        self.results = os.path.abspath(args.results) if getattr(args, "results", None) else None
        self.lists, self.writable = lists, writable
        self.series = all_series(lists, args.series)
        self.only_k = {float(k) for k in getattr(args, "stiffness", None) or []}
        self.running = {}      # pid -> (stage, start time, steps before)
        self.failed_here = {}  # stage key -> exit code, in this queue's lifetime
        self.cache_path = os.path.join(self.root, ".campaign-check-cache.json")
        self.cache = read_json(self.cache_path) or {}
        self.cache_dirty = False
        self.binary_sha = sha256(self.bagnold)
        self._version = None

    # bagnold check, remembered across sessions (each call costs an MPI start). run.initial is
    # left out: nothing resolved depends on the start (check only echoes it), so a stiffness's
    # segments share one call (a walk made one a stage), and the run itself reads its start.
    def check(self, scene, sets):
        sets = [s for s in sets if not s.startswith("run.initial=")]
        with open(scene, "rb") as f:
            scene_sha = hashlib.sha256(f.read()).hexdigest()
        key = hashlib.sha256(json.dumps([self.binary_sha, scene, scene_sha, sets]).encode()).hexdigest()
        if key not in self.cache:
            argv = [self.bagnold, "check", scene] + [w for s in sets for w in ("--set", s)]
            r = subprocess.run(argv, capture_output=True, text=True, env=child_env())
            if r.returncode != 0:
                raise ValueError(f"{' '.join(argv)}: exit {r.returncode}: {r.stderr.strip() or r.stdout.strip()}")
            self.cache[key] = run_state.scene_keys(r.stdout)
            self.cache_dirty = True
        return self.cache[key]

    def save_cache(self):
        if self.writable and self.cache_dirty:
            write_atomic(self.cache_path, json.dumps(self.cache))
            self.cache_dirty = False

    def version(self):
        if self._version is None:
            r = subprocess.run([self.bagnold, "--version"], capture_output=True, text=True, env=child_env())
            self._version = r.stdout.strip()
        return self._version

    def journal_path(self, series):
        return os.path.join(self.root, "table2", series.name, "campaign.jsonl")

    def journal(self, series):
        events = []
        try:
            with open(self.journal_path(series)) as f:
                for line in f:
                    try:
                        events.append(json.loads(line))
                    except ValueError:
                        pass  # a line cut short by a crash
        except OSError:
            pass
        return events

    def log_event(self, series, event):
        path = self.journal_path(series)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "a") as f:
            f.write(json.dumps(event) + "\n")

    # --- one series, walked from its start to the first stage that is not done ---------------
    def chute_stage(self, series, name, kind, k, rank, length_spec, initial):
        scene = series.scene(k)
        out = os.path.join(self.root, "table2", series.name, name)
        base = list(series.spec.get("set", []))
        try:
            dt = float(self.check(scene, base)["resolved"]["dt"])
        except (OSError, ValueError, KeyError) as e:  # e.g. no scene for this stiffness: not a crash
            stage = Stage(series, name, kind, k, rank, scene, base, out)
            stage.state, stage.note = "failed", str(e)[:300]
            return stage
        sets = list(base)
        if "steps" in length_spec:
            steps = int(length_spec["steps"])
        else:
            sample = max(1, round(length_spec["sample"] / dt)) if "sample" in length_spec else None
            block = 4 * (sample or 1)
            steps = block * max(1, round(length_spec["length"] / dt / block))
            if sample:
                sets.append(f"run.sample_every={sample}")
        sets.insert(len(base), f"run.steps={steps}")
        if "checkpoint" in length_spec:
            sets.append(f"output.checkpoint_every={max(1, round(length_spec['checkpoint'] / dt))}")
        if "thermo" in length_spec:
            sets.append(f"run.thermo_every={max(1, round(length_spec['thermo'] / dt))}")
        if initial:
            sets.append(f'run.initial="{initial}"')
        sets += list(length_spec.get("set", []))
        stage = Stage(series, name, kind, k, rank, scene, sets, out)
        stage.dt, stage.initial = dt, initial
        self.evaluate(stage)
        return stage

    def evaluate(self, stage):
        try:
            resolved = self.check(stage.scene, stage.sets)
        except (OSError, ValueError) as e:
            stage.state, stage.note = "failed", str(e)[:300]
            return
        state, stage.steps, stage.target = run_state.run_state(stage.out, resolved)
        stage.summary = read_json(os.path.join(stage.out, "summary.json"))
        if stage.kind == "ed" and stage.summary:
            stage.steps = stage.summary.get("collisions", 0)
        mine = [pid for pid, (s, _, _) in self.running.items() if s.key == stage.key]
        other = None if mine else running_elsewhere(stage.out)
        if mine or other:
            state = "running"
            stage.note = "" if mine else f"running elsewhere (pid {other})"
            stage.steps = max(stage.steps, logged_step(stage.out))
        elif state in RUN_STATES:
            ends = [e for e in self.journal(stage.series) if e.get("stage") == stage.name and e["event"] == "end"]
            # A queue retries, once, what failed before it started; status shows the last verdict.
            if stage.key in self.failed_here or (not self.writable and ends and failed_launch(ends[-1])):
                rc = self.failed_here.get(stage.key, ends[-1]["rc"] if ends else "?")
                state, stage.note = "failed", f"exit {rc}: {last_line(stage.out)}"
        elif state == "failed":
            stage.note = str((stage.summary or {}).get("failure", ""))[:200]
        start = (stage.summary or {}).get("start")
        changed = changed_settings(ED_SETTINGS if stage.kind == "ed" else CHUTE_SETTINGS, resolved,
                                   (stage.summary or {}).get("scene", {})) if state == "done" else []
        if state == "done" and stage.initial and start and start != f"initial {stage.initial}":
            # Made from another state than the list now gives it (e.g. a longer relax cap added
            # segments before it): taking it as done would chain the series through a stale run.
            state, stage.note = "stale", f"made from '{start}', the list starts it from {stage.initial}: move the folder aside to redo it"
        elif changed:
            state, stage.note = "stale", f"made with other settings ({'; '.join(changed)}): move the folder aside to redo it"
        stage.state = state

    def walk(self, series):
        """The series' stages in order, up to the first one that is not done (ED stages do not
        hold the walk up)."""
        spec = series.spec
        relax = spec["relax"]
        source = series.develop_source(self.root)
        develop = self.chute_stage(series, "develop", "develop", series.stiffness[0], -1, spec["develop"],
                                   source and os.path.join(source, "checkpoint.h5"))
        if source and develop.state in RUN_STATES and not chain_drift.finished(source):
            develop.state, develop.note = "waiting", f"for {source} to finish"
        stages = [develop]
        if develop.state != "done":
            return stages
        previous = develop
        for rank, k in enumerate(series.stiffness):
            numbered, earlier = 0, 0.0  # relax segments, and sqrt(d/g) run, at this stiffness before this try
            for attempt in range(1, relax["tries"] + 1):
                segments, relaxed = self.relaxation(series, k, rank, numbered, previous, stages)
                if relaxed is None or (not relaxed and relax["not_relaxed"] == "stop"):
                    return stages
                previous, relax_time = segments[-1], sum(s.steps * s.dt for s in segments)
                produce = self.chute_stage(series, f"k{k}_produce" + (f"{attempt:02d}" if attempt > 1 else ""),
                                           "produce", k, rank, spec["produce"], previous.checkpoint())
                produce.relax = {"relaxed": relaxed, "time": relax_time, "segments": len(segments),
                                 "segment_length": relax["segment"], "cap": relax["cap"], "try": attempt,
                                 "time_at_stiffness": earlier + relax_time,
                                 "verdicts": [(s.summary or {}).get("flow_state") for s in segments],
                                 "stages": [s.name for s in segments]}
                stages.append(produce)
                if produce.state != "done":
                    return stages
                previous = produce
                # Judged over the chain, not by the produce's own window (chain_drift.py): at the
                # first stiffness every segment continues the develop, and so does a later try's
                # first segment its previous produce; after a switch the first holds the
                # relaxation and is left out.
                judged = segments if rank == 0 or attempt > 1 else segments[1:]
                self.judge(produce, judged + [produce])
                # A lucky steady window in a flow still on its way (the chain's drift significant and
                # beyond the tolerance) relaxes again from the produce's state and produces anew.
                if produce.chain_verdict not in relax["again_after"]:
                    break
                numbered += len(segments)
                earlier += relax_time + produce.steps * produce.dt
            stands = produce
            if produce.chain_verdict in relax["extend_after"]:
                stands = self.extension(series, k, rank, produce, judged + [produce])
                stages.append(stands)
            if spec.get("ed") and stands.chain_verdict in spec["ed_run"]["accept"]:
                ed = self.ed_stage(series, k, rank, stands)
                stages += [ed] + self.long_boxes(series, k, rank, ed)
        return stages

    def judge(self, produce, chain):
        """The produce's chain statistics and verdict over the windows of `chain` (chain_drift.py)."""
        relax = produce.series.spec["relax"]
        produce.chain = chain_drift.chain_stats([chain_drift.window(x.out) for x in chain], relax["chain_chunk"])
        produce.chain_verdict = chain_drift.verdict(produce.chain, chain_tolerance(relax, produce.series.spec["produce"]))

    def extension(self, series, k, rank, produce, chain):
        """k<K>_extend: a second production from the produce's end, after a chain whose verdict is
        one of relax.extend_after (default "unknown": its drift neither significant nor bounded,
        the chain too short to say), judged over the chain and both productions. It is a branch,
        as the ED stage is: the next stiffness still starts from the produce, so nothing made
        downstream changes. When done, the stiffness's row and its ED stage stand on it."""
        ext = self.chute_stage(series, f"k{k}_extend", "produce", k, rank, series.spec["produce"], produce.checkpoint())
        ext.relax = dict(produce.relax, extends=produce.name,
                         time_at_stiffness=produce.relax["time_at_stiffness"] + produce.steps * produce.dt)
        if ext.state == "done":
            self.judge(ext, chain + [ext])
        return ext

    def relaxation(self, series, k, rank, numbered, previous, stages):
        """One relaxation at stiffness k from `previous`: segments k<K>_relax<numbered + 1>, …
        appended to stages until one is accepted (relaxed True) or the cap is reached (False);
        relaxed None when the walk ends here (a segment not done, or arrested)."""
        relax, segments = series.spec["relax"], []
        while True:
            seg = self.chute_stage(series, f"k{k}_relax{numbered + len(segments) + 1:02d}", "relax", k,
                                   rank, {"length": relax["segment"], **relax}, previous.checkpoint())
            stages.append(seg)
            if seg.state != "done":
                return segments, None
            segments.append(seg)
            previous = seg
            verdict = (seg.summary or {}).get("flow_state", "unknown")
            if verdict in relax["accept"] and slow_enough(seg.summary, relax, series.spec["produce"]):
                return segments, True
            if verdict == "arrested":
                seg.state, seg.note = "arrested", "arrested: the series ends here"
                return segments, None
            if len(segments) * relax["segment"] >= relax["cap"] * (1 - 1e-9):  # nominal lengths
                seg.state = "not relaxed"
                seg.note = (f"no {'/'.join(relax['accept'])} verdict in "
                            f"{sum(s.steps * s.dt for s in segments):.4g} sqrt(d/g)")
                return segments, False

    def ed_stage(self, series, k, rank, produce):
        ed = series.spec["ed_run"]
        phi = produce.summary["bulk"]["phi"]["mean"]
        sets = [f"shear_box.phi={phi!r}", f"shear_box.e_n={fmt(series.e)}", "shear_box.e_t=1.0"]
        sets += list(ed.get("set", []))
        stage = Stage(series, f"k{k}_ed", "ed", k, rank, ed["scene"], sets,
                      os.path.join(self.root, "table2", series.name, f"k{k}_ed"))
        stage.source = produce
        self.evaluate(stage)
        return stage

    def long_boxes(self, series, k, rank, ed):
        """k<K>_ed_long_s<seed>: after a shear box whose verdict is one of ed_run.long.after
        (default "drifting"), the same box again with ed_run.long.set (longer), once per seed:
        whether the drift ends steady or in inelastic collapse, and what a box that lasts says."""
        long = series.spec["ed_run"].get("long")
        if not long or ed.state != "done" or ed.summary.get("flow_state") not in long["after"]:
            return []
        boxes = []
        for seed in long["seeds"]:
            stage = Stage(series, f"{ed.name}_long_s{seed}", "ed", k, rank, ed.scene,
                          ed.sets + list(long["set"]) + [f"run.seed={seed}"], f"{ed.out}_long_s{seed}")
            stage.source, stage.seed = ed.source, seed
            self.evaluate(stage)
            boxes.append(stage)
        return boxes

    # --- results ----------------------------------------------------------------------------
    def times(self, series, names):
        """Wall and CPU seconds summed over the journaled launches of the named stages, the
        hosts, the binaries, and how many launches went unjournaled (runs this tool took over)."""
        wall = cpu = 0.0
        hosts, binaries = set(), set()
        for e in self.journal(series):
            if e.get("stage") in names and e["event"] == "end":
                wall += e["wall_s"]
                cpu += e["cpu_s"]
                hosts.add(e["host"])
            if e.get("stage") in names and e["event"] == "start":
                binaries.add(f"{e['bagnold']} sha256:{e['bagnold_sha256']}")
        first, count = {}, {}
        for e in self.journal(series):
            first.setdefault(e["stage"], e)
            count[e["stage"]] = count.get(e["stage"], 0) + (1 if e["event"] == "start" else -1)
        # Unmeasured: never launched by this tool, first launched by it as a --restart (work done
        # before), or a launch without its end (the queue was killed while it ran).
        unmeasured = [n for n in names if n not in first or "--restart" in first[n].get("argv", [])
                      or count[n] > 0]
        return {"wall_s": wall, "cpu_s": cpu, "hosts": sorted(hosts), "binaries": sorted(binaries),
                "unmeasured_launches": unmeasured}

    def provenance(self, stage, chain_names, series_names):
        git = subprocess.run(["git", "-C", CHECKOUT, "rev-parse", "HEAD"], capture_output=True, text=True)
        dirty = subprocess.run(["git", "-C", CHECKOUT, "status", "--porcelain", "--", ".",
                                ":!tests/regression/table2"], capture_output=True, text=True)
        own = self.times(stage.series, [stage.name])
        version = self.version()
        commit = [line.split()[-1] for line in version.splitlines() if "commit" in line.lower()]
        return {"bagnold_version": version.splitlines()[0] if version else "",
                "bagnold_commit": commit[0] if commit else None,
                "bagnold": self.bagnold, "bagnold_sha256": self.binary_sha,
                "binaries_used": own["binaries"],
                "checkout": CHECKOUT,
                "checkout_commit": (git.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")) or None,
                "campaign_list": stage.series.spec["path"],
                "scene": stage.scene, "set": stage.sets, "out": stage.out,
                "host": HOST, "hosts": own["hosts"], "date": now(),
                "wall_s": own["wall_s"], "cpu_s": own["cpu_s"],
                "chain": {"stages": chain_names, **self.times(stage.series, chain_names)},
                "series_so_far": {"stages": series_names, **self.times(stage.series, series_names)}}

    def write_results(self, stage, stages):
        if not self.results or not self.writable:
            return
        s = stage.summary
        names = [x.name for x in stages[: stages.index(stage) + 1]]
        produce = stage.source if stage.kind == "ed" else stage
        arrested = stage.state == "arrested"
        if stage.kind == "ed":
            chain = [stage.name]
        elif arrested:  # what ran at this stiffness up to the segment that arrested (as time_at_stiffness)
            chain = [x.name for x in stages[: stages.index(stage) + 1] if x.k == stage.k and x.kind in ("relax", "produce")]
        else:  # the relaxation, the production extended (if any), the production
            chain = produce.relax["stages"] + [produce.relax[key] for key in ("extends",) if key in produce.relax] + [stage.name]
        record = {"series": stage.series.name, "stage": stage.name, "family": stage.series.family,
                  "e_n": stage.series.e, "theta_deg": stage.series.theta, "k_n": float(stage.k),
                  "summary": {key: s[key] for key in ("engine", "steps", "particles", "collisions", "sim_time",
                                                      "flow_state", "flow_state_test", "drifts", "energy_balance",
                                                      "force_variants", "error_convention", "diagnostics", "bulk", "start",
                                                      "integration", "wall_s", "order", "failure",
                                                      "tc_elastic_fraction") if key in s},
                  "resolved": (s.get("scene") or {}).get("resolved"),
                  "relaxation": produce.relax,
                  "provenance": self.provenance(stage, chain, names)}
        if stage.kind == "ed":
            record["chute"] = {"stage": produce.name, "bulk": produce.summary["bulk"],
                               "flow_state": produce.summary["flow_state"], "chain_verdict": produce.chain_verdict}
        elif arrested:
            record["arrested"] = {"stages": chain, "time_at_stiffness": sum(x.steps * x.dt for x in stages
                                                                            if x.name in chain)}
        else:
            record["chain_drift"] = {**(stage.chain or {}), "verdict": stage.chain_verdict}
        write_atomic(os.path.join(self.results, stage.series.name, stage.name + ".json"),
                     json.dumps(record, indent=1, sort_keys=False) + "\n")
        row = {"series": stage.series.name, "stage": stage.name, "family": stage.series.family,
               "e_n": stage.series.e, "theta_deg": stage.series.theta, "k_n": float(stage.k),
               "flow_state": s.get("flow_state")}
        if stage.kind != "ed":  # the Coulomb cap, if the scene has one (the figures' model: table.model)
            row["mu"] = ((s.get("scene") or {}).get("contact") or {}).get("mu")
        p = record["provenance"]
        if arrested:  # a result too (issue 19): where, after how long, and its Q6 among the bulk values
            row.update({"time_at_stiffness": record["arrested"]["time_at_stiffness"], "steps": s["steps"],
                        "dt": stage.dt, "particles": s.get("particles")})
        elif stage.kind == "produce":
            row.update({"relaxed": produce.relax["relaxed"], "relax_time": produce.relax["time"],
                        "time_at_stiffness": produce.relax["time_at_stiffness"], "try": produce.relax["try"],
                        "relax_segments": produce.relax["segments"], "production_time": s["steps"] * stage.dt,
                        "steps": s["steps"], "dt": stage.dt, "particles": s.get("particles")})
            for name in ("kinetic_energy", "mass_flux"):  # summary "drifts", or the older "flow_state_test"
                drift = (s.get("drifts") or {}).get(name) or (s.get("flow_state_test") or {}).get(f"{name}_drift") or {}
                row[f"drift.{name}.slope"] = drift.get("slope", drift.get("mean"))
                row[f"drift.{name}.err"] = drift.get("err")
            c = record["chain_drift"]
            for key in ("verdict", "windows", "time", "chunk", "rms_z", "sign_changes", "drift_per_100",
                        "drift_per_100_err"):
                row[f"chain.{key}"] = c.get(key)
        else:
            row.update({"phi": produce.summary["bulk"]["phi"]["mean"], **({"seed": stage.seed} if stage.seed else {})})
            for name in ("phi", "T_star", "nu_star", "coordination"):
                collect.flatten(produce.summary["bulk"].get(name), f"chute.{name}", row)
            row.update({k: v for k, v in box_row.row(s).items() if k != "wall_s" and not k.startswith("bulk.")})
        row.update({"wall_s": p["wall_s"], "cpu_s": p["cpu_s"], "chain_cpu_s": p["chain"]["cpu_s"],
                    "series_cpu_s": p["series_so_far"]["cpu_s"],
                    "unmeasured": " ".join(p["series_so_far"]["unmeasured_launches"]),
                    "host": " ".join(p["hosts"]) or HOST, "date": p["date"], "bagnold": p["bagnold_version"],
                    "bagnold_sha256": p["bagnold_sha256"], "checkout_commit": p["checkout_commit"]})
        collect.flatten(s.get("bulk"), "bulk", row)
        collect.flatten(s.get("energy_balance"), "energy_balance", row)
        collect.flatten(s.get("force_variants"), "force_variants", row)
        table = "ed_long.csv" if stage.seed else "ed_matched.csv" if stage.kind == "ed" else f"{stage.series.family}.csv"
        replace_row(os.path.join(self.results, table), row, beside=bool(stage.seed))

    def ensure_results(self, stages):
        """Writes what is new: done produce and ED stages, a segment that arrested, and an ED stage
        that failed numerically (inelastic collapse, overlap): a hard-sphere box that has no sheared
        state at the chute's phi is that row's result."""
        for stage in stages:
            landed = (stage.kind in ("produce", "ed") and stage.state == "done") or stage.state == "arrested" or \
                (stage.kind == "ed" and stage.state == "failed" and (stage.summary or {}).get("failure"))
            if landed and self.results and self.writable:  # a dry run or `status` writes nothing
                path = os.path.join(self.results, stage.series.name, stage.name + ".json")
                old = read_json(path)
                if not old or (old.get("summary") or {}).get("wall_s") != stage.summary.get("wall_s") or \
                        (stage.kind == "produce" and (old.get("chain_drift") or {}).get("verdict") != stage.chain_verdict):
                    self.write_results(stage, stages)
                    print(f"{now()} results: {stage.series.name} {stage.name} -> {path}", flush=True)

    # --- the queue --------------------------------------------------------------------------
    def ready(self):
        """(stages ready to start, all walked stages, any failed). Series that are past their
        develop stage go first, in the list's order, so that whole k-series (what the limit
        k -> infinity is extrapolated from) land first; develop stages take the slots left."""
        ready, walked, failed = [], {}, False
        for order, series in enumerate(self.series):
            stages = self.walk(series)
            walked[series.name] = stages
            failed |= any(s.state in ("failed", "stale") for s in stages)
            ready += [(s.kind == "develop", order, s) for s in stages
                      if s.state in RUN_STATES and (not self.only_k or float(s.k) in self.only_k)]
        self.save_cache()
        return [s for _, _, s in sorted(ready, key=lambda t: t[:2])], walked, failed

    def launch(self, stage):
        argv = stage.argv(self.bagnold)
        os.makedirs(stage.out, exist_ok=True)
        log = os.path.join(stage.out, "run.log")
        with open(log, "a") as f:
            f.write(f"# campaign.py {now()} on {HOST}: {' '.join(argv)}\n")
        blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGTERM, signal.SIGINT})
        try:
            pid = os.posix_spawn(argv[0], argv, child_env(), setsid=True, setsigmask=(),
                                 file_actions=[(os.POSIX_SPAWN_OPEN, 0, "/dev/null", os.O_RDONLY, 0),
                                               (os.POSIX_SPAWN_OPEN, 1, log, os.O_WRONLY | os.O_APPEND, 0),
                                               (os.POSIX_SPAWN_DUP2, 1, 2)])
            self.running[pid] = (stage, time.time(), stage.steps)
        except OSError as e:  # e.g. the binary is being rebuilt: this stage fails, the queue goes on
            self.failed_here[stage.key] = f"not started: {e}"
            print(f"{now()} cannot start {stage.series.name} {stage.name}: {e}", flush=True)
            return
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
        self.log_event(stage.series, {"event": "start", "stage": stage.name, "time": now(), "host": HOST,
                                      "pid": pid, "bagnold": self.bagnold, "bagnold_sha256": self.binary_sha,
                                      "argv": argv, "steps": stage.steps, "target": stage.target})
        print(f"{now()} start {stage.series.name} {stage.name} ({stage.state}, {stage.progress()}) pid {pid}", flush=True)

    def reap(self, pid, status, usage, stopping):
        stage, t0, before = self.running.pop(pid)
        rc = os.waitstatus_to_exitcode(status)
        self.evaluate(stage)
        self.log_event(stage.series, {"event": "end", "stage": stage.name, "time": now(), "host": HOST,
                                      "pid": pid, "rc": rc, "wall_s": round(time.time() - t0, 3),
                                      "cpu_s": round(usage.ru_utime + usage.ru_stime, 3),
                                      "steps_before": before, "steps": stage.steps, "state": stage.state,
                                      "stopped": stopping})
        if rc != 0 and not (stopping and stage.state in RUN_STATES):
            self.failed_here[stage.key] = rc
        print(f"{now()} end {stage.series.name} {stage.name} rc={rc} {stage.state} "
              f"{stage.progress()}, {usage.ru_utime + usage.ru_stime:.1f} s CPU", flush=True)


def chain_tolerance(relax, produce):
    """The relative kinetic-energy change per 100 sqrt(d/g) a produced flow may drift by and still
    stand for its stiffness: relax.drift_per_production over the production's length (0.1 if unset)."""
    bound = relax.get("drift_per_production")
    length = produce.get("length")
    return (0.1 if bound is None else bound) * (100.0 / length if length else 1.0)


def slow_enough(summary, relax, produce):
    """A relax segment's drifts, as rates, bounded within relax.drift_per_production over the
    production's length: |slope| + 2 err <= that x segment / production for the kinetic energy
    and the mass flux. The segment's own verdict bounds its drift within 0.1 of the segment, which
    allows a production several times longer to drift by several times that."""
    bound = relax.get("drift_per_production")
    if bound is None:
        return True
    length = produce.get("length")
    scale = relax["segment"] / length if length else 1.0
    for name in ("kinetic_energy", "mass_flux"):
        d = ((summary or {}).get("drifts") or {}).get(name) or {}
        slope, err = d.get("slope"), d.get("err")
        if slope is None or err is None or abs(slope) + 2 * err > bound * scale:
            return False
    return True


def failed_launch(end):
    return end["rc"] != 0 and not end.get("stopped")


def logged_step(out):
    """The step of the last progress line in OUT/run.log (0 if none): how far a running stage is."""
    step = 0
    try:
        with open(os.path.join(out, "run.log"), errors="replace") as f:
            for line in f:
                words = line.split()
                if len(words) > 2 and words[0].isdigit():
                    step = int(words[0])
    except OSError:
        pass
    return step


def last_line(out):
    try:
        with open(os.path.join(out, "run.log"), errors="replace") as f:
            lines = [line.strip() for line in f if line.strip() and not line.startswith("# campaign.py")]
        return lines[-1][:200] if lines else ""
    except OSError:
        return ""


def child_env():
    env = dict(os.environ)
    if os.geteuid() == 0:  # as cluster/mpi_env.sh: Open MPI refuses root unless told
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    return env


def running_elsewhere(out):
    """The pid of a live process (not ours) whose command line has `--out OUT`, else None."""
    target = os.path.realpath(out)
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                words = f.read().decode(errors="replace").split("\0")
            cwd = os.readlink(f"/proc/{entry}/cwd")
        except OSError:
            continue
        if not any(w.endswith("bagnold") or "bagnold-" in os.path.basename(w) for w in words[:2]):
            continue
        for i, word in enumerate(words[:-1]):
            if word == "--out" and os.path.realpath(os.path.join(cwd, words[i + 1])) == target:
                return int(entry)
    return None


def replace_row(path, row, beside=False):
    """Put row into the CSV at path, replacing the row of the same series and stiffness (one row
    per stiffness: a later try's produce replaces the earlier try's); beside: only the row of the
    same stage, the stiffness's others kept (the seeds of one longer shear box)."""
    header, rows, line_end = results_merge.read(path)
    text = {k: ("true" if v is True else "false" if v is False else repr(v) if isinstance(v, float) else v)
            for k, v in row.items()}
    group = [r for r in rows if beside and results_merge.key(r) == results_merge.key(text) and r["stage"] != text["stage"]]
    header, rows, _ = results_merge.merge_rows(header, rows, list(text), sorted(group + [text], key=lambda r: r["stage"]))
    write_atomic(path, results_merge.render(header, rows, line_end))


# --- commands -----------------------------------------------------------------------------
def pid_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def queue_pid(root):
    try:
        with open(os.path.join(root, "campaign.pid")) as f:
            pid = int(f.read().split()[0])
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            if b"campaign.py" in f.read():
                return pid
    except (OSError, ValueError, IndexError):
        pass
    return None


def cmd_run(args, lists):
    if not args.dry_run:
        os.makedirs(args.root, exist_ok=True)
    if args.background:
        argv = [sys.executable, os.path.abspath(__file__)] + [a for a in sys.argv[1:] if a != "--background"]
        with open(os.path.join(args.root, "campaign.log"), "a") as log, open(os.devnull) as null:
            child = subprocess.Popen(argv, stdin=null, stdout=log, stderr=log, start_new_session=True)
        for _ in range(100):
            if queue_pid(args.root) == child.pid or child.poll() is not None:
                break
            time.sleep(0.1)
        if child.poll() is not None:
            print(f"campaign.py: the queue exited at once (rc {child.returncode}); see "
                  f"{args.root}/campaign.log", file=sys.stderr)
            return child.returncode or 1
        print(f"campaign.py: queue pid {child.pid}; log {args.root}/campaign.log; stop with "
              f"`{os.path.relpath(__file__)} stop --root {args.root}`")
        return 0
    if not args.dry_run:
        lock = open(os.path.join(args.root, "campaign.lock"), "w")  # held while the queue lives
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            print(f"campaign.py: a queue already runs on {args.root} (pid {queue_pid(args.root)})", file=sys.stderr)
            return 2
        write_atomic(os.path.join(args.root, "campaign.pid"), f"{os.getpid()}\n")
    campaign = Campaign(args, lists, writable=not args.dry_run)
    stopping = []

    def on_signal(signum, _frame):
        if not stopping:
            print(f"{now()} {signal.Signals(signum).name}: stopping; each run checkpoints and exits", flush=True)
        stopping.append(signum)
        for pid in list(campaign.running):
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass

    if not args.dry_run:
        signal.signal(signal.SIGTERM, on_signal)
        signal.signal(signal.SIGINT, on_signal)
        print(f"{now()} queue pid {os.getpid()} on {HOST}: {len(campaign.series)} series, --jobs {args.jobs}, "
              f"root {campaign.root}, results {campaign.results}, {campaign.bagnold}", flush=True)
    try:
        changed, last_walk, failed = True, 0.0, False
        while True:
            if not stopping and (changed or time.time() - last_walk > 30):
                ready, walked, failed = campaign.ready()
                for stages in walked.values():
                    campaign.ensure_results(stages)
                changed, last_walk = False, time.time()
                if args.dry_run:
                    for stage in ready[: args.jobs]:
                        print(f"would start {stage.series.name} {stage.name} ({stage.state}, "
                              f"{stage.steps}/{stage.target}): {' '.join(stage.argv(campaign.bagnold))}")
                    return 0
                # Runs in ROOT that another process started (develop.sh's) take a slot too.
                elsewhere = sum(s.state == "running" and s.note.startswith("running elsewhere")
                                for stages in walked.values() for s in stages)
                for stage in ready:
                    if len(campaign.running) + elsewhere >= args.jobs:
                        break
                    if any(s.series is stage.series and s.kind != "ed" and stage.kind != "ed"
                           for s, _, _ in campaign.running.values()):
                        continue  # one main-chain stage of a series at a time
                    campaign.launch(stage)
                if not campaign.running and not elsewhere:
                    for stage in [st for stages in walked.values() for st in stages if st.state == "waiting"]:
                        print(f"{now()} not started: {stage.series.name} {stage.name}, waiting {stage.note}", flush=True)
                    break
            if stopping and not campaign.running:
                break
            pid, status, usage = os.wait4(-1, os.WNOHANG) if campaign.running else (0, 0, None)
            if pid:
                campaign.reap(pid, status, usage, bool(stopping))
                changed = True
            else:
                time.sleep(0.5)
    finally:
        campaign.save_cache()
        if not args.dry_run and queue_pid(args.root) == os.getpid():
            os.remove(os.path.join(args.root, "campaign.pid"))
    print(f"{now()} queue {'stopped' if stopping else 'finished'}", flush=True)
    return 1 if failed and not stopping else 0


def cmd_status(args, lists):
    campaign = Campaign(args, lists, writable=False)
    pid = queue_pid(args.root)
    if pid:
        # The queue's own children are "running" when their last journal event is a start.
        for series in campaign.series:
            open_starts = {}
            for e in campaign.journal(series):
                if e["event"] == "start":
                    open_starts[e["stage"]] = e
                else:
                    open_starts.pop(e["stage"], None)
            for name, e in open_starts.items():
                if pid_alive(e["pid"]):
                    stage = Stage(series, name, "", "", 0, "", [], "")
                    campaign.running[e["pid"]] = (stage, 0, 0)
    print(f"queue: {'pid ' + str(pid) if pid else 'not running'}; root {campaign.root}")
    print(f"{'series':40s} {'stage':16s} {'state':12s} {'steps':>21s} {'cpu_s':>9s}  flow / note")
    for series in campaign.series:
        stages = campaign.walk(series)
        times = {}
        for e in campaign.journal(series):
            if e["event"] == "end":
                times[e["stage"]] = times.get(e["stage"], 0.0) + e["cpu_s"]
        for s in stages:
            flow = (s.summary or {}).get("flow_state", "") if s.state != "running" else ""
            if s.chain_verdict:  # a produce: its window's verdict, then its chain's
                c = s.chain or {}
                flow += f"; chain {s.chain_verdict}" + (f" {100 * c['drift_per_100']:+.1f} ± "
                                                        f"{100 * c['drift_per_100_err']:.1f} %/100" if c else "")
            cpu = f"{times[s.name]:.0f}" if s.name in times else "-"
            steps = s.progress().removesuffix(" steps")
            print(f"{series.name:40s} {s.name:16s} {s.state:12s} {steps:>21s} {cpu:>9s}  "
                  f"{flow} {s.note}".rstrip())
        main = [s for s in stages if s.kind != "ed"][-1]
        cost = relaxation_left(series.spec, stages, main, times)
        if cost:
            print(f"{series.name:40s} {'left':16s} k = {main.k}: at most {cost[0]} relax segments and a produce, "
                  f"{cost[2] / 3600:.2g} core-hours at the {cost[1]:.0f} CPU s a segment measured at this k")
        left = series.stiffness[series.stiffness.index(main.k) + (main.kind == "produce"):]
        if main.kind == "develop":
            left = series.stiffness
        if left and main.state not in ("arrested", "failed"):
            print(f"{series.name:40s} {'then':16s} relax + produce at k = {', '.join(left)}")
    return 0


def relaxation_left(spec, stages, main, times):
    """(relax segments left to the cap at most, CPU s per segment, CPU s with the produce) of a
    series that stands in a relaxation (`main`, its last stage, a relax segment not done), from
    the CPU its done segments of this stiffness took (the journal's, `times`); None where it does
    not stand in one or no segment of this stiffness is done yet. A measurement, not a model: the
    softer stiffnesses' costs say nothing of this one's."""
    if main.kind != "relax" or main.state not in RUN_STATES + ("running",):
        return None
    at_k = [s for s in stages if s.k == main.k and s.kind in ("relax", "produce")]
    produced = [i for i, s in enumerate(at_k) if s.kind == "produce"]
    this_try = [s for s in at_k[produced[-1] + 1 if produced else 0:] if s.kind == "relax" and s.state == "done"]
    measured = [times[s.name] for s in at_k if s.kind == "relax" and s.state == "done" and s.name in times]
    if not measured:
        return None
    relax, per = spec["relax"], sum(measured) / len(measured)
    left = round(relax["cap"] / relax["segment"]) - len(this_try)
    return left, per, per * (left + spec["produce"]["length"] / relax["segment"])


def cmd_stop(args):
    pid = queue_pid(args.root)
    if not pid:
        print(f"campaign.py: no queue runs on {args.root}", file=sys.stderr)
        return 1
    os.kill(pid, signal.SIGTERM)
    print(f"campaign.py: SIGTERM to queue pid {pid}; its runs checkpoint and exit", flush=True)
    if args.no_wait:
        return 0
    while pid_alive(pid) and queue_pid(args.root) == pid:
        time.sleep(0.2)
    print("campaign.py: stopped")
    return 0


def cmd_merge(args):
    """Results into the committed folder (results_merge.plan); every file is made before any is
    written, so a bad row leaves the folder as it was."""
    stiffnesses = {as_float(k) for k in args.stiffness or []}
    if None in stiffnesses:
        raise ValueError(f"--stiffness: expected numbers such as 2e5, found {' '.join(args.stiffness)}")
    into = os.path.abspath(args.into)
    if args.groups_of and not os.path.isdir(args.groups_of):
        raise ValueError(f"--groups-of {args.groups_of}: expected a results folder")
    only = results_merge.groups(args.groups_of, args.series, stiffnesses) if args.groups_of else None
    writes = results_merge.plan(args.sources, into, args.series, stiffnesses, only=only)
    for path, text in writes.items():
        write_atomic(path, text)
    print(f"campaign.py: merged into {into}: {len(writes)} file(s) changed")
    return 0


def cmd_sets(args):
    spec = load_list(args.list)
    for item in (spec["ed_run"] if args.ed else spec).get("set", []):
        print(f"--set\n{item}")
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    default_bin = os.environ.get("BAGNOLD", os.path.join(CHECKOUT, "build", "release", "bagnold"))
    p = sub.add_parser("merge")
    p.add_argument("sources", nargs="+", metavar="RESULTS")
    p.add_argument("--into", default=os.path.join(CHECKOUT, "tests", "regression", "table2"))
    p.add_argument("--series", action="append")
    p.add_argument("--stiffness", action="append")
    p.add_argument("--groups-of", metavar="RESULTS", help="take only the (series, stiffness) groups whose rows "
                   "the results folder RESULTS holds")
    p = sub.add_parser("sets")
    p.add_argument("list", metavar="LIST")
    p.add_argument("--ed", action="store_true")
    for name in ("run", "status", "stop"):
        p = sub.add_parser(name)
        p.add_argument("--root", default="/work/campaign")
        if name == "stop":
            p.add_argument("--no-wait", action="store_true")
            continue
        p.add_argument("lists", nargs="+", metavar="LIST")
        p.add_argument("--bagnold", default=default_bin)
        p.add_argument("--series", action="append")
        if name == "run":
            p.add_argument("--jobs", type=int, default=1)
            p.add_argument("--stiffness", action="append")
            p.add_argument("--results", default=os.path.join(CHECKOUT, "tests", "regression", "table2"))
            p.add_argument("--background", action="store_true")
            p.add_argument("--dry-run", action="store_true")
    args = parser.parse_args(argv)
    if args.command == "stop":
        return cmd_stop(args)
    try:
        if args.command in ("merge", "sets"):
            return cmd_merge(args) if args.command == "merge" else cmd_sets(args)
        lists = [load_list(path) for path in args.lists]
        if not os.access(args.bagnold, os.X_OK):
            raise ValueError(f"no bagnold binary at {args.bagnold} (build it, or give --bagnold)")
        if args.command == "run" and args.jobs < 1:
            raise ValueError("--jobs is at least 1")
        listed = sorted({fmt(k) for spec in lists for k in spec["stiffness"]}, key=float)
        for k in (args.stiffness or []) if args.command == "run" else []:
            if as_float(k) not in {float(x) for x in listed}:
                raise ValueError(f"--stiffness {k}: expected one of the lists' stiffnesses ({', '.join(listed)})")
        return cmd_run(args, lists) if args.command == "run" else cmd_status(args, lists)
    except (OSError, ValueError, KeyError) as e:
        print(f"campaign.py: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
