#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""cluster/ against a real single-node SLURM: starts munged, slurmctld and slurmd on a private
configuration (own munge socket and key, free ports, state under a temporary folder), then
  1. a job-array sweep (cluster/slurm/sweep.sh) over two tiny chutes (22 and 24 degrees, 1000 steps,
     1 task each, srun when it offers pmix, else mpirun) and one tiny event-driven shear box;
  2. one chained run on 2 tasks (mpirun) whose wall limit is a few times shorter than its stepping time, so it
     checkpoints, submits its successor and continues until run.steps; and a chained shear box on 1 task,
     whose summary.json must equal that of the same box run in one go;
  2c. a tiny campaign (cluster/campaign.py) as a chain of cluster/slurm/campaign.sbatch jobs, each
     stopped at a short wall and continued by its successor until every stage is done;
  3. the same sweep again, which finds every run done and only says so;
then cluster/collect.py, and checks: every run has a summary.json, the chained run reached its
step count over >= 2 jobs, the CSV and the HDF5 have one row per run with the values set.
Stops the daemons by their PIDs at the end. When SLURM or munge is missing or does not come up it
prints "SLURM could not start: <reason>" and exits 77 (CTest's SKIP_RETURN_CODE).
Usage: test_slurm.py BAGNOLD_BINARY SOURCE_DIR"""
import csv
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

BINARY, SOURCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
SKIP = 77
DAEMONS = ("munged", "slurmctld", "slurmd")
CLIENTS = ("munge", "unmunge", "sbatch", "squeue", "sinfo", "scancel", "scontrol", "srun")
CHUTE_STEPS = 1000
# The sweep's --set goes to every scene, so it sets a key both kinds read; each scene holds its own length.
SWEEP_SETS = ["run.seed=2"]
SHEAR_BOX_LENGTH = {"count": 100, "collisions_per_particle": 200, "equilibrate_collisions_per_particle": 200}
CHAIN_WALL_S = 2  # run.wall_limit of each chained job; bagnold stops 5 % before it
CHAIN_WALLS = 10  # the chain's steps, in wall limits at the sweep's speed
# A tiny campaign (test_campaign.py's: 200 spheres, two 0.05 sqrt(d/g) relax segments, a 0.1
# produce, a 100-sphere box) whose develop, 1.5 x 10^6 steps, takes about 12 s on an idle core:
# longer than CAMPAIGN_WALL_S, so a wall falls inside it and a successor must resume it.
CAMPAIGN_WALL_S = 6
CAMPAIGN_LIST = {
    "family": "linear_frictionless", "e_n": [0.8], "theta": [23], "stiffness": ["2e5"], "ed": True,
    "scene": os.path.join(SOURCE, "input", "table2", "linear_frictionless", "k{k}_e{e}_theta{theta}.toml"),
    "set": ["particles.count=200", "box.base_x=5.0", "box.base_z=5.0", "run.equilibrate_steps=0",
            "diagnostics.bulk=[2.0,6.0]", "run.thermo_every=1000000"],
    "develop": {"steps": 1500000, "set": ["run.sample_every=500", "output.checkpoint_every=100000"]},
    "relax": {"segment": 0.05, "cap": 0.1, "sample": 0.005, "checkpoint": 0.01, "chain_chunk": 0.01,
              "again_after": [], "extend_after": []},
    "produce": {"length": 0.1, "sample": 0.005, "checkpoint": 0.01},
    "ed_run": {"set": ["shear_box.count=100", "shear_box.collisions_per_particle=20",
                       "shear_box.equilibrate_collisions_per_particle=20"],
               "accept": ["steady", "slow drift", "unknown", "accelerating", "decelerating"]}}


class CannotStart(Exception):
    pass


def free_port():
    with socket.socket() as s:
        s.bind(("", 0))
        return s.getsockname()[1]


def wait_for(what, predicate, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.5)
    return False


def alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True


class LocalSlurm:
    """munged + slurmctld + slurmd under DIR, stopped by their PIDs."""

    def __init__(self, tmp):
        self.dir = tmp
        self.pids = {}
        self.env = {k: v for k, v in os.environ.items()
                    if not k.startswith(("SLURM_", "SBATCH_", "SRUN_", "BAGNOLD"))}
        self.env["SLURM_CONF"] = os.path.join(tmp, "slurm.conf")

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def run(self, *args, timeout=30, check=True):
        r = subprocess.run(list(args), env=self.env, capture_output=True, text=True, timeout=timeout)
        if check and r.returncode != 0:
            raise RuntimeError(f"{' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
        return r

    def start(self):
        missing = [n for n in DAEMONS if not shutil.which(n, path="/usr/sbin:/usr/bin:/sbin:/bin")]
        missing += [n for n in CLIENTS if not shutil.which(n)]
        if missing:
            raise CannotStart(f"missing {' '.join(missing)} (cluster/install_deps.sh installs them)")
        if os.geteuid() != 0:
            raise CannotStart("not root (slurmd must run as root to start jobs)")
        munge = self.path("munge")
        os.makedirs(munge)
        os.chmod(self.dir, 0o755)  # munged wants its socket folder and those above it searchable by all
        os.chmod(munge, 0o755)
        key = os.path.join(munge, "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        socket_path = os.path.join(munge, "munge.socket")
        self.launch("munged", ["/usr/sbin/munged", f"--socket={socket_path}", f"--key-file={key}",
                               f"--log-file={munge}/munged.log", f"--pid-file={munge}/munged.pid",
                               f"--seed-file={munge}/munged.seed"], f"{munge}/munged.pid", f"{munge}/munged.log")
        cred = subprocess.run(["munge", "-S", socket_path, "-n"], capture_output=True, timeout=10)
        check = subprocess.run(["unmunge", "-S", socket_path], input=cred.stdout, capture_output=True, timeout=10)
        if check.returncode != 0:
            raise CannotStart(f"munge credential not accepted: {check.stderr.decode().strip()}")

        host = socket.gethostname().split(".")[0]
        for d in ("state", "spool"):
            os.makedirs(self.path(d))
        conf = f"""ClusterName=bagnoldtest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={socket_path}
CredType=cred/munge
StateSaveLocation={self.path('state')}
SlurmdSpoolDir={self.path('spool')}
SlurmctldLogFile={self.path('slurmctld.log')}
SlurmdLogFile={self.path('slurmd.log')}
SlurmctldPidFile={self.path('slurmctld.pid')}
SlurmdPidFile={self.path('slurmd.pid')}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
SchedulerParameters=sched_interval=2
NodeName={host} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} State=UNKNOWN
PartitionName=test Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""
        with open(self.env["SLURM_CONF"], "w") as f:
            f.write(conf)
        self.launch("slurmctld", ["/usr/sbin/slurmctld"], self.path("slurmctld.pid"), self.path("slurmctld.log"))
        self.launch("slurmd", ["/usr/sbin/slurmd"], self.path("slurmd.pid"), self.path("slurmd.log"))
        idle = lambda: self.run("sinfo", "-h", "-o", "%T", check=False).stdout.strip() == "idle"  # noqa: E731
        if not wait_for("node idle", idle, 30):
            state = self.run("sinfo", "-h", "-o", "%T", check=False)
            raise CannotStart(f"node not idle after 30 s ({(state.stdout + state.stderr).strip()}); "
                              f"see {self.path('slurmd.log')}")

    def launch(self, name, command, pid_file, log_file):
        r = subprocess.run(command, env=self.env, capture_output=True, text=True, timeout=30)
        if not wait_for(name, lambda: os.path.exists(pid_file) and open(pid_file).read().strip(), 10):
            tail = open(log_file).read().strip().splitlines()[-1:] if os.path.exists(log_file) else []
            raise CannotStart(f"{name} did not start (exit {r.returncode}): "
                              f"{(r.stderr.strip() or ' '.join(tail))[:300]}")
        self.pids[name] = int(open(pid_file).read().strip())

    def stop(self):
        """Cancels what is left of the jobs, stops the daemons; returns those still alive."""
        if "slurmctld" in self.pids:
            jobs = self.run("squeue", "-h", "-o", "%A", check=False).stdout.split()
            if jobs:
                self.run("scancel", *jobs, check=False)
                wait_for("jobs gone", lambda: not self.run("squeue", "-h", check=False).stdout.strip(), 30)
        left = []
        for name in reversed(DAEMONS):  # slurmd, slurmctld, munged: each by its own PID
            pid = self.pids.pop(name, None)
            if pid is None or not alive(pid):
                continue
            os.kill(pid, signal.SIGTERM)
            if not wait_for(name, lambda: not alive(pid), 15):
                os.kill(pid, signal.SIGKILL)
                if not wait_for(name, lambda: not alive(pid), 5):
                    left.append(f"{name} (pid {pid})")
        return left

    def jobs(self):
        return self.run("squeue", "-h", "-o", "%i %T %j", check=False).stdout.strip()


def write_scenes(tmp):
    """Two chutes from the shipped steady state at 22 and 24 degrees, one shear box."""
    default = open(os.path.join(SOURCE, "input", "default.toml")).read()
    steady = os.path.join(SOURCE, "input", "default_steady.h5")
    scenes = {}
    for angle in (22, 24):
        text = re.sub(r"(?m)^angle_deg = .*$", f"angle_deg = {angle}.0", default)
        text = re.sub(r'(?m)^initial = .*$', f'initial = "{steady}"', text)
        scenes[f"chute/a{angle}"] = re.sub(r"(?m)^steps = .*$", f"steps = {CHUTE_STEPS}", text)
    text = open(os.path.join(SOURCE, "input", "shear_box.toml")).read()
    for key, value in SHEAR_BOX_LENGTH.items():
        text = re.sub(rf"(?m)^{key} = .*$", f"{key} = {value}", text)
    scenes["shear/box"] = text
    paths = {}
    for name, text in scenes.items():
        path = os.path.join(tmp, "scenes", name + ".toml")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        paths[name] = path
    return paths


def chain_log(run_dir):
    path = os.path.join(run_dir, "chain.log")
    if not os.path.exists(path):
        return []
    return [dict(w.split("=", 1) for w in line.split() if "=" in w) for line in open(path)]


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failures.append(what)


def wait_until_idle(slurm, timeout):
    return wait_for("all jobs ended", lambda: not slurm.jobs(), timeout)


def main():
    tmp = tempfile.mkdtemp(prefix="bagnold-slurm-", dir="/tmp")  # short: the munge socket path
    slurm = LocalSlurm(tmp)
    check = Checks()
    started = time.monotonic()
    try:
        try:
            slurm.start()
        except (CannotStart, OSError, subprocess.SubprocessError) as e:
            print(f"SLURM could not start: {e}")
            return SKIP
        print(f"SLURM up in {time.monotonic() - started:.1f} s under {tmp}")
        env = dict(slurm.env, BAGNOLD=BINARY)
        scenes = write_scenes(tmp)
        sweep_root = os.path.join(tmp, "sweep")
        sweep_cmd = [os.path.join(SOURCE, "cluster", "slurm", "sweep.sh"), "--out", sweep_root]
        for s in SWEEP_SETS:
            sweep_cmd += ["--set", s]
        sweep_cmd += [scenes["chute/a22"], scenes["chute/a24"], scenes["shear/box"], "--", "--ntasks=1",
                      "--time=5:00"]

        # 1. the sweep
        r = subprocess.run(sweep_cmd, env=env, capture_output=True, text=True, timeout=60)
        check(r.returncode == 0 and r.stdout.strip().isdigit(), f"sweep.sh submits an array job ({r.stderr.strip()})")
        check(wait_until_idle(slurm, 120), f"sweep done within 120 s ({slurm.jobs()})")
        runs = {name: os.path.join(sweep_root, name) for name in scenes}
        summaries = {}
        for name, run in runs.items():
            path = os.path.join(run, "summary.json")
            check(os.path.exists(path), f"{name}: summary.json")
            summaries[name] = json.load(open(path)) if os.path.exists(path) else {}
            log = chain_log(run)
            check(len(log) == 1 and log[0].get("state") == "done" and log[0].get("rc") == "0",
                  f"{name}: one job, done ({log})")
        for name in ("chute/a22", "chute/a24"):
            s = summaries[name]
            check(s.get("steps") == CHUTE_STEPS and s.get("ranks") == 1, f"{name}: {CHUTE_STEPS} steps on 1 rank")
        check(summaries["shear/box"].get("engine") == "event_driven", "shear/box: event-driven engine")
        check(all(s.get("scene", {}).get("run", {}).get("seed") == 2 for s in summaries.values()),
              "sweep.sh --set run.seed=2 reached every run")
        print(f"sweep launcher: {chain_log(runs['chute/a22'])[:1]}")

        # 2. the chain: steps for about ten wall limits at the speed the sweep measured. Ten, not
        # three: the sweep's 1000-step runs share the two cores and include their start, so the
        # 2-rank chain has run up to three times faster than that rate, and once finished in one job.
        rate = summaries["chute/a22"].get("particle_steps_per_s", 0) / summaries["chute/a22"].get("particles", 1)
        chain_steps = int(min(200000, max(2000, CHAIN_WALLS * CHAIN_WALL_S * rate)) // 100 * 100)
        chain_run = os.path.join(tmp, "chain", "run")
        os.makedirs(os.path.dirname(chain_run))
        chain_env = dict(env, BAGNOLD_WALL_LIMIT=f"00:00:{CHAIN_WALL_S:02d}", BAGNOLD_LAUNCH="mpirun",
                         BAGNOLD_MAX_CHAIN="25")
        t0 = time.monotonic()
        r = subprocess.run(["sbatch", "--parsable", "--ntasks=2", "--time=5:00",
                            f"--output={os.path.dirname(chain_run)}/slurm-%j.out",
                            os.path.join(SOURCE, "cluster", "slurm", "run.sbatch"), scenes["chute/a22"], chain_run,
                            "--set", f"run.steps={chain_steps}"], env=chain_env, capture_output=True, text=True,
                           timeout=60)
        check(r.returncode == 0, f"chained run submitted, {chain_steps} steps on 2 tasks ({r.stderr.strip()})")
        check(wait_until_idle(slurm, 240), f"chain done within 240 s ({slurm.jobs()})")
        log = chain_log(chain_run)
        print(f"chain: {len(log)} jobs in {time.monotonic() - t0:.0f} s: "
              + ", ".join(f"{j.get('job')}:{j.get('steps')}:{j.get('state')}" for j in log))
        summary_path = os.path.join(chain_run, "summary.json")
        chain_summary = json.load(open(summary_path)) if os.path.exists(summary_path) else {}
        check(chain_summary.get("steps") == chain_steps, f"chain: reached {chain_steps} steps")
        # summary.json's "start" names how the run began (a restart reproduces it byte for byte);
        # the chain log shows each later job continuing from the step the one before reached.
        last_from = str((log[-1] if log else {}).get("steps", "")).split("->")[0]
        check(chain_summary.get("ranks") == 2 and last_from not in ("", "0"),
              f"chain: 2 ranks, last job restarted from the checkpoint (from step {last_from})")
        check(len(log) >= 2 and len({j.get("job") for j in log}) == len(log), f"chain: {len(log)} >= 2 jobs")
        check(bool(log) and log[-1].get("state") == "done"
              and all(j.get("state") == "interrupted" and j.get("next") for j in log[:-1]),
              "chain: each job but the last submitted a successor, the last is done")

        # 2b. a shear-box chain on 1 task, about four wall limits at the sweep's collision rate (its
        # runs are short, so the rate is a low estimate), and never under 6 x 10^6 collisions: on an
        # idle core (1.6 x 10^6 per second) that is still two wall limits. It must end as the same
        # box run in one go does (summary.json but for its timing fields).
        box_rate = summaries["shear/box"].get("collisions_per_s", 0)
        box_per_particle = int(min(2e5, max(6e4, 4 * CHAIN_WALL_S * box_rate / 100)))
        box_sets = ["--set", "shear_box.count=100", "--set", "shear_box.equilibrate_collisions_per_particle=200",
                    "--set", f"shear_box.collisions_per_particle={box_per_particle}"]
        box_run = os.path.join(tmp, "box_chain", "run")
        os.makedirs(os.path.dirname(box_run))
        r = subprocess.run(["sbatch", "--parsable", "--ntasks=1", "--time=5:00",
                            f"--output={os.path.dirname(box_run)}/slurm-%j.out",
                            os.path.join(SOURCE, "cluster", "slurm", "run.sbatch"), scenes["shear/box"], box_run,
                            *box_sets], env=chain_env, capture_output=True, text=True, timeout=60)
        check(r.returncode == 0, f"shear-box chain submitted ({r.stderr.strip()})")
        check(wait_until_idle(slurm, 240), f"shear-box chain done within 240 s ({slurm.jobs()})")
        log = chain_log(box_run)
        print("shear-box chain: " + ", ".join(f"{j.get('job')}:{j.get('state')}" for j in log))
        check(len(log) >= 2 and log[-1].get("state") == "done"
              and all(j.get("state") == "interrupted" and j.get("next") for j in log[:-1]),
              f"shear-box chain: {len(log)} >= 2 jobs, each but the last submitted a successor")
        whole = os.path.join(tmp, "box_whole")
        r = subprocess.run([BINARY, "run", scenes["shear/box"], *box_sets, "--out", whole], capture_output=True,
                           text=True, timeout=300)

        def box_summary(run):
            path = os.path.join(run, "summary.json")
            s = json.load(open(path)) if os.path.exists(path) else {}
            for key in ("wall_s", "collisions_per_s"):
                s.pop(key, None)
            s.get("scene", {}).get("run", {}).pop("wall_limit", None)
            s.get("scene", {}).pop("output", None)
            return s
        check(r.returncode == 0 and box_summary(whole) and box_summary(whole) == box_summary(box_run),
              "shear-box chain: summary.json as the uninterrupted run's")

        # 2c. a campaign queue as a chain of jobs (cluster/slurm/campaign.sbatch): each job's queue is
        # stopped at a short wall (its runs checkpoint), the job submits its successor, and the
        # successors resume every stage until the campaign is done, with its rows written.
        campaign_root = os.path.join(tmp, "campaign")
        campaign_list = os.path.join(tmp, "campaign_list.json")
        with open(campaign_list, "w") as f:
            json.dump(CAMPAIGN_LIST, f)
        r = subprocess.run(["sbatch", "--parsable", "-N1", "-c", "1", "--time=5:00", f"--output={tmp}/campaign-%j.out",
                            os.path.join(SOURCE, "cluster", "slurm", "campaign.sbatch"), campaign_list,
                            "--root", campaign_root, "--results", os.path.join(campaign_root, "results")],
                           env=dict(env, BAGNOLD_WALL_LIMIT=f"00:00:{CAMPAIGN_WALL_S:02d}", BAGNOLD_MAX_CHAIN="20"),
                           capture_output=True, text=True, timeout=60)
        check(r.returncode == 0, f"campaign chain submitted ({r.stderr.strip()})")
        check(wait_until_idle(slurm, 300), f"campaign chain done within 300 s ({slurm.jobs()})")
        chain_path = os.path.join(campaign_root, "campaign-chain.log")
        jobs = [dict(w.split("=", 1) for w in line.split() if "=" in w) for line in open(chain_path)] \
            if os.path.exists(chain_path) else []
        print("campaign chain: " + ", ".join(f"{j.get('job')}:{j.get('state')}" for j in jobs))
        check(len(jobs) >= 2 and jobs[-1].get("state") == "done"
              and all(j.get("state") == "interrupted" and j.get("next") for j in jobs[:-1]),
              f"campaign chain: {len(jobs)} >= 2 jobs, each but the last stopped at its wall and submitted a successor")
        series = os.path.join(campaign_root, "table2", "linear_frictionless_e0.8_theta23")
        events = [json.loads(line) for line in open(os.path.join(series, "campaign.jsonl"))] \
            if os.path.exists(os.path.join(series, "campaign.jsonl")) else []
        ends = [e for e in events if e["event"] == "end"]
        check([e["stage"] for e in ends if e["state"] == "done"] ==
              ["develop", "k2e5_relax01", "k2e5_relax02", "k2e5_produce", "k2e5_ed"],
              f"campaign chain: every stage done once, in order ({[(e['stage'], e['state']) for e in ends]})")
        check(any(e["stage"] == "develop" and e["stopped"] and e["state"] == "resumable" for e in ends),
              "campaign chain: the develop stopped at a wall and resumed by a successor")
        rows = list(csv.DictReader(open(os.path.join(campaign_root, "results", "linear_frictionless.csv")))) \
            if os.path.exists(os.path.join(campaign_root, "results", "linear_frictionless.csv")) else []
        check([r["stage"] for r in rows] == ["k2e5_produce"], "campaign chain: the produce's row landed")

        # 3. the same sweep again: nothing left to do
        r = subprocess.run(sweep_cmd, env=env, capture_output=True, text=True, timeout=60)
        check(r.returncode == 0 and wait_until_idle(slurm, 60), "sweep submitted again and ended")
        last = [open(os.path.join(run, "chain.log")).read().splitlines()[-1] for run in runs.values()
                if os.path.exists(os.path.join(run, "chain.log"))]
        check(len(last) == len(runs) and all("nothing to do" in line for line in last),
              "sweep again: every run found done")

        # 4. the collector
        table_csv, table_h5 = os.path.join(tmp, "runs.csv"), os.path.join(tmp, "runs.h5")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "cluster", "collect.py"), sweep_root,
                            os.path.dirname(chain_run), "--csv", table_csv, "--h5", table_h5],
                           capture_output=True, text=True, timeout=60)
        check(r.returncode == 0, f"collect.py ({r.stderr.strip()})")
        expected = {runs["chute/a22"]: (22.0, CHUTE_STEPS), runs["chute/a24"]: (24.0, CHUTE_STEPS),
                    runs["shear/box"]: (None, None), chain_run: (22.0, chain_steps)}
        rows = {row["run"]: row for row in csv.DictReader(open(table_csv))} if r.returncode == 0 else {}
        check(sorted(rows) == sorted(expected), f"CSV: one row per run ({sorted(rows)})")
        for run, (angle, steps) in expected.items():
            row = rows.get(run, {})
            if angle is not None:
                check(float(row.get("scene.chute.angle_deg") or "nan") == angle
                      and row.get("steps") == str(steps) and row.get("scene.run.steps") == str(steps),
                      f"CSV {os.path.relpath(run, tmp)}: angle {angle}, {steps} steps")
                check(row.get("bulk.coordination.mean") not in (None, "") and row.get("flow_state") != "",
                      f"CSV {os.path.relpath(run, tmp)}: bulk values and flow state")
            else:
                check(row.get("engine") == "event_driven" and row.get("steps") == "",
                      "CSV shear/box: event-driven row, no steps")
        try:
            import h5py
            with h5py.File(table_h5) as f:
                t = f["table"]
                h5_runs = list(t["run"].asstr()[:])
                check(sorted(h5_runs) == sorted(expected) and t.attrs["rows"] == len(expected),
                      "HDF5: one row per run")
                angles = dict(zip(h5_runs, t["scene.chute.angle_deg"][:]))
                check(angles.get(runs["chute/a24"]) == 24.0 and angles.get(chain_run) == 22.0
                      and t["scene.chute.angle_deg"].dtype == "float64", "HDF5: scene.chute.angle_deg")
                steps = dict(zip(h5_runs, t["steps"][:]))
                check(steps.get(chain_run) == chain_steps, "HDF5: steps of the chained run")
        except (OSError, KeyError) as e:
            check(False, f"HDF5 table readable ({e})")
    finally:
        left = slurm.stop()
        if left:
            check(False, f"daemons stopped ({', '.join(left)} still running; {tmp} kept)")
        if check.failures:
            for name in ("slurmctld.log", "slurmd.log"):
                if os.path.exists(slurm.path(name)):
                    print(f"--- {name} (last lines)")
                    print("\n".join(open(slurm.path(name)).read().splitlines()[-15:]))
            for folder, _, files in os.walk(tmp):
                for f in files:
                    if f.endswith(".out") or f == "chain.log":
                        print(f"--- {os.path.join(folder, f)}")
                        print("\n".join(open(os.path.join(folder, f)).read().splitlines()[-12:]))
        if not left:
            shutil.rmtree(tmp, ignore_errors=True)
    print(f"{len(check.failures)} failures, {time.monotonic() - started:.0f} s")
    return 1 if check.failures else 0


if __name__ == "__main__":
    sys.exit(main())
