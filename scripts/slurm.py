"""A campaign on a SLURM cluster (scripts/campaign submit, status).

One job array per method, each task one run (`scripts/campaign run FILE --out DIR --only ID`,
which resumes a run as `run` does: a stopped particle run from its checkpoint, a VOF run from
its latest complete time directory), and the report as a job depending on both
(`--dependency=afterany`). The batch scripts go to DIR/slurm/ so they can be read and
resubmitted by hand; DIR/slurm/jobs.json records which job and task each run was given, so that
`status` can ask the scheduler about it and a second `submit` leaves queued and running runs
alone.
"""
import os
import shlex
import subprocess
import sys

from weirlab import files, readers

# Memory a run asks for: mps scene's estimate of the run's arrays (particles and neighbour lists,
# or cells) and a fixed part for the program and its libraries, rounded up to 100 MB.
BASE_MB = {"mps": 300, "foam": 600}


def memory_mb(run, scene_resolved):
    est = scene_resolved["estimate"]["mps_memory_bytes" if run["method"] == "mps" else "foam_memory_bytes"]
    mb = BASE_MB[run["method"]] + est / 2 ** 20
    return int(-(-mb // 100) * 100)


def batch_script(campaign_file, out, method, runs, memory, options, campaign_cmd):
    """The sbatch script of one method's array: its task k runs runs[k]."""
    workers = max(r["workers"] for r in runs)
    lines = ["#!/bin/bash",
             "#SBATCH --job-name=weirlab-%s" % method,
             "#SBATCH --array=0-%d" % (len(runs) - 1),
             "#SBATCH --output=%s" % os.path.join(out, "slurm", "logs", "%x-%A_%a.out")]
    # a particle run is one process with threads; a VOF run of N ranks is mpirun -np N (foam_run)
    lines += ["#SBATCH --ntasks=1", "#SBATCH --cpus-per-task=%d" % workers] if method == "mps" else \
             ["#SBATCH --ntasks=%d" % workers, "#SBATCH --cpus-per-task=1"]
    lines.append("#SBATCH --mem=%dM" % memory)
    for key in ("partition", "account", "time"):
        if options.get(key):
            lines.append("#SBATCH --%s=%s" % (key, options[key]))
    lines += ["", "# task k runs the k-th id; the runner resumes what an earlier task left",
              "ids=(%s)" % " ".join(shlex.quote(r["id"]) for r in runs),
              "export OMP_NUM_THREADS=%d" % workers,
              "exec %s run %s --out %s --jobs 1 --only \"${ids[$SLURM_ARRAY_TASK_ID]}\"" % (
                  shlex.quote(campaign_cmd), shlex.quote(os.path.abspath(campaign_file)), shlex.quote(out)), ""]
    return "\n".join(lines)


def report_script(out, options, campaign_cmd):
    lines = ["#!/bin/bash", "#SBATCH --job-name=weirlab-report", "#SBATCH --ntasks=1", "#SBATCH --cpus-per-task=1",
             "#SBATCH --mem=1000M", "#SBATCH --output=%s" % os.path.join(out, "slurm", "logs", "%x-%j.out")]
    for key in ("partition", "account"):
        if options.get(key):
            lines.append("#SBATCH --%s=%s" % (key, options[key]))
    lines += ["", "exec %s report %s" % (shlex.quote(campaign_cmd), shlex.quote(out)), ""]
    return "\n".join(lines)


def sbatch(script, dependency=None):
    """Submits a script; its job id."""
    cmd = ["sbatch", "--parsable"] + (["--dependency=afterany:" + ":".join(dependency)] if dependency else []) + [script]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(cmd), (p.stderr or p.stdout).strip()))
    return p.stdout.strip().split(";")[0]


def read_jobs(out):
    return readers.json_or_none(os.path.join(out, "slurm", "jobs.json")) or {}


def queue_states(jobs):
    """{"JOB_TASK": state} of the recorded tasks the scheduler still knows: squeue for queued and
    running ones, then sacct where the site keeps accounting, else scontrol (finished jobs stay
    there for MinJobAge)."""
    arrays = sorted({j.split("_")[0] for j in jobs.values()})
    states = {}
    if not arrays:
        return states
    p = subprocess.run(["squeue", "-h", "-r", "-o", "%i|%T", "-j", ",".join(arrays)], capture_output=True, text=True)
    if p.returncode != 0 and "Invalid job id" not in p.stderr:
        raise RuntimeError("squeue: " + p.stderr.strip())
    for line in p.stdout.split():
        job, state = line.split("|")
        states[job] = state
    p = subprocess.run(["sacct", "-n", "-P", "-X", "-o", "JobID,State", "-j", ",".join(arrays)], capture_output=True, text=True)
    if p.returncode == 0:
        for line in p.stdout.split():
            job, state = line.split("|")[:2]
            states.setdefault(job, state.split()[0])
    for task in jobs.values():
        if task in states:
            continue
        p = subprocess.run(["scontrol", "-o", "show", "job", task], capture_output=True, text=True)
        for field in p.stdout.split():
            if field.startswith("JobState="):
                states[task] = field.split("=", 1)[1]
    return states


ACTIVE = ("PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "RESIZING")


def submit(campaign, out, pending, options, campaign_cmd, resolve_scene):
    """Writes and (unless dry_run) submits the arrays of the runs not done and not in the queue;
    returns the sbatch command lines. `pending` are the campaign's runs whose run.json is not done;
    `resolve_scene(run)` gives a run's resolved scene (mps scene)."""
    jobs = read_jobs(out)
    states = {} if options.get("dry_run") else queue_states(jobs)
    todo = [r for r in pending if states.get(jobs.get(r["id"], ""), "") not in ACTIVE]
    if not todo:
        return [], todo
    os.makedirs(os.path.join(out, "slurm", "logs"), exist_ok=True)
    lines, arrays = [], []
    for method in ("mps", "foam"):
        runs = [r for r in todo if r["method"] == method]
        if not runs:
            continue
        memory = max(memory_mb(r, resolve_scene(r)) for r in runs)
        path = os.path.join(out, "slurm", method + ".sbatch")
        files.write_text(path, batch_script(campaign["file"], out, method, runs, memory, options, campaign_cmd))
        lines.append("sbatch --parsable %s" % path)
        if not options.get("dry_run"):
            job = sbatch(path)
            arrays.append(job)
            for k, r in enumerate(runs):
                jobs[r["id"]] = "%s_%d" % (job, k)
    path = os.path.join(out, "slurm", "report.sbatch")
    files.write_text(path, report_script(out, options, campaign_cmd))
    lines.append("sbatch --parsable --dependency=afterany:%s %s" % (":".join(arrays or ["JOBS"]), path))
    if not options.get("dry_run"):
        jobs["report"] = sbatch(path, arrays)
        files.write_json(os.path.join(out, "slurm", "jobs.json"), jobs, indent=1)
    return lines, todo


def status_rows(plan_runs, out, run_record):
    """Per run: id, method, the run's own status (run.json), its task and the scheduler's state."""
    jobs = read_jobs(out)
    try:
        states = queue_states(jobs) if jobs else {}
    except RuntimeError as e:  # the runs' own records are still worth showing
        print("warning: %s: the scheduler does not answer (%s)" % (out, e), file=sys.stderr)
        states = {}
    rows = []
    for p in plan_runs:
        r = run_record(p["id"])
        task = jobs.get(p["id"])
        rows.append({"id": p["id"], "method": p["method"], "status": r.get("status", "not started"),
                     "time_reached": r.get("time_reached"), "reason": r.get("reason", ""),
                     "job": task or "-", "slurm": states.get(task, "-") if task else "-"})
    report = jobs.get("report")
    return rows, (report or "-", states.get(report, "-") if report else "-")
