# SPDX-License-Identifier: MIT
"""What runs the variants. A Runner takes jobs (one `granula run` of one
variant's config into its folder) and reports, as an iterator of events, when
each starts and finishes. The study only submits jobs and reads the events
and the run folders, so another runner (a cluster scheduler) can replace
LocalRunner without touching the rest:

    class SlurmArrayRunner(Runner):
        def submit(self, job): self.jobs.append(job)
        def events(self):
            # write one sbatch script with --array=0-(N-1) whose task k runs
            #   granula run CONFIG_k --out RUN_DIR_k --threads T --quiet > RUN_DIR_k/run.log 2>&1
            #   and writes its exit code and wall time to RUN_DIR_k/exit.json;
            # sbatch it, then poll squeue/sacct (or the exit.json files): yield
            # Started(job) when a task is seen running, Finished(...) when done.

and one more entry in make_runner() and in the schema's runner.type enum.
"""
import os
import signal
import subprocess
import time
from dataclasses import dataclass


@dataclass
class Job:
    variant: str      # the variant's name
    run_dir: str      # absolute: the run's --out folder, which holds config.json
    config: str       # absolute path of config.json
    threads: int      # --threads of the run
    log: str          # absolute: the run's stdout and stderr


@dataclass
class Started:
    job: Job


@dataclass
class Finished:
    job: Job
    exit_code: int          # as a shell reports it: 128 + N for signal N
    wall_time_s: float      # of the process, start to exit
    interrupted: bool       # stopped by a signal from outside (Ctrl-C, kill): no result, run it again next time


class Runner:
    """submit() every job, then iterate events() until it ends; cancel() stops
    what still runs (the study calls it on Ctrl-C)."""

    def submit(self, job):
        raise NotImplementedError

    def events(self):
        raise NotImplementedError

    def cancel(self):
        pass

    def describe(self):
        return type(self).__name__


def run_command(granula, job):
    return [granula, "run", job.config, "--out", job.run_dir, "--threads", str(job.threads), "--quiet"]


class LocalRunner(Runner):
    """Up to `jobs` granula processes at once on this machine."""

    def __init__(self, granula, jobs):
        self.granula = granula
        self.jobs = max(1, jobs)
        self.queue = []
        self.running = {}  # Popen -> (job, start time, log file)

    def describe(self):
        return f"{self.jobs} parallel process{'es' if self.jobs != 1 else ''} on this machine"

    def submit(self, job):
        self.queue.append(job)

    def events(self):
        while self.queue or self.running:
            while self.queue and len(self.running) < self.jobs:
                job = self.queue.pop(0)
                log = open(job.log, "wb")
                process = subprocess.Popen(run_command(self.granula, job), stdin=subprocess.DEVNULL, stdout=log,
                                           stderr=subprocess.STDOUT, cwd=job.run_dir)
                self.running[process] = (job, time.monotonic(), log)
                yield Started(job)
            done = [p for p in self.running if p.poll() is not None]
            if not done:
                time.sleep(0.05)
                continue
            for p in done:
                job, start, log = self.running.pop(p)
                log.close()
                code = p.returncode
                interrupted = code < 0 and -code in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT)
                yield Finished(job, 128 - code if code < 0 else code, time.monotonic() - start, interrupted)

    def cancel(self):
        self.queue.clear()
        for p in list(self.running):
            if p.poll() is None:
                p.terminate()
        deadline = time.monotonic() + 5
        for p, (job, start, log) in list(self.running.items()):
            try:
                p.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            log.close()
        self.running.clear()


def make_runner(kind, granula, jobs):
    """The runner named by the study's runner.type."""
    if kind == "local":
        return LocalRunner(granula, jobs)
    raise ValueError(f"unknown runner type {kind!r}")


def default_jobs(jobs, threads):
    """runner.jobs, or for 0 the cores divided by the threads per run."""
    if jobs > 0:
        return jobs
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, cores // threads) if threads > 0 else 1
