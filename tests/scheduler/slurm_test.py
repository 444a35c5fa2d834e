#!/usr/bin/python3
"""docs/scheduling.md's Slurm recipes, run on a Slurm of one node started on this machine.

Usage: slurm_test.py ROTVIZ REPO WORK

Starts munged, slurmctld and slurmd on localhost (a generated slurm.conf, a fresh munge key and
free ports, all under WORK; stopped at the end however the test ends), writes the job scripts
with the document's own block, then:
- submits the animation's job array (four tasks of `rotviz animate --shard auto`) and requires
  the union of the shards' frames to be byte-identical to one process's frames;
- submits it again and cancels one task (`scancel JOB_1`) once it has written a frame: every
  frame left is whole (byte-identical to one process's), some of that task's are missing, and
  the document's join (`rotviz animate ... --resume`) completes them to the same bytes;
- the same for the list of figures (`rotviz batch --shard auto`), a cancelled task completed by
  `rotviz batch ... --resume`.
Exits 77 (ctest: skipped) with the reason when Slurm or munge is not installed
(slurm-wlm, munge), the test does not run as root (slurmd needs it), or a Slurm before 23.02
(Debian 12's) finds no cgroup file system mounted (a chroot or container without one).
"""
import os
import re
import shlex
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

ROTVIZ, REPO, WORK = (Path(a).resolve() for a in sys.argv[1:4])
SBIN = ["/usr/sbin", "/sbin", "/usr/bin", "/bin"]


def tool(name):
    return shutil.which(name, path=os.pathsep.join([os.environ.get("PATH", "")] + SBIN))


def skip(reason):
    print("SKIPPED: " + reason)
    sys.exit(77)


def slurm_version():
    text = subprocess.run([tool("slurmd"), "-V"], capture_output=True, text=True).stdout
    return tuple(int(n) for n in re.findall(r"(\d+)\.(\d+)", text)[0])


def cgroups_mounted():
    with open("/proc/self/mounts") as mounts:
        return any(line.split()[1].startswith("/sys/fs/cgroup") and
                   line.split()[2] in ("cgroup", "cgroup2") for line in mounts)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def files_of(folder):
    """name -> bytes, temporaries (NAME.tmp-XXXXXX) and the lock file left out."""
    out = {}
    if folder.is_dir():
        for f in sorted(folder.iterdir()):
            if ".tmp-" not in f.name and not f.name.endswith(".rotviz-lock"):
                out[f.name] = f.read_bytes()
    return out


class Slurm:
    """A Slurm of one node: munged, slurmctld and slurmd, under `root`."""

    def __init__(self, root):
        self.root = root
        self.processes = []
        root.mkdir(parents=True, exist_ok=True)
        for sub in ("munge", "state", "spool"):
            (root / sub).mkdir(exist_ok=True)
        (root / "munge").chmod(0o700)
        key = root / "munge" / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        host = socket.gethostname().split(".")[0]
        self.conf = root / "slurm.conf"
        self.conf.write_text("\n".join([
            "ClusterName=rotviz-test",
            "SlurmctldHost=%s(127.0.0.1)" % host,
            "SlurmctldPort=%d" % free_port(),
            "SlurmdPort=%d" % free_port(),
            "SlurmUser=root",
            "AuthType=auth/munge",
            "CredType=cred/munge",
            "AuthInfo=socket=%s" % (root / "munge" / "munge.sock"),
            "StateSaveLocation=%s" % (root / "state"),
            "SlurmdSpoolDir=%s" % (root / "spool"),
            "SlurmctldPidFile=%s" % (root / "slurmctld.pid"),
            "SlurmdPidFile=%s" % (root / "slurmd.pid"),
            "SlurmctldLogFile=%s" % (root / "slurmctld.log"),
            "SlurmdLogFile=%s" % (root / "slurmd.log"),
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_CPU",
            "JobAcctGatherType=jobacct_gather/none",
            "AccountingStorageType=accounting_storage/none",
            "MpiDefault=none",
            "ReturnToService=2",
            "KillWait=5",
            "NodeName=%s NodeAddr=127.0.0.1 CPUs=%d State=UNKNOWN" % (host, os.cpu_count() or 1),
            "PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
            ""]))
        # Slurm 23.02 and later start a cgroup plugin in slurmd even for proctrack/linuxproc and
        # task/none; a system without /sys/fs/cgroup (a container, a chroot) has none to give.
        if slurm_version() >= (23, 2):
            (root / "cgroup.conf").write_text("CgroupPlugin=disabled\n")
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))

    def start(self):
        m = self.root / "munge"
        self.daemon([tool("munged"), "--foreground", "--force", "--socket=%s" % (m / "munge.sock"),
                     "--key-file=%s" % (m / "munge.key"), "--pid-file=%s" % (m / "munged.pid"),
                     "--log-file=%s" % (m / "munged.log"), "--seed-file=%s" % (m / "seed")])
        deadline = time.time() + 30
        while not (m / "munge.sock").exists() and time.time() < deadline:
            time.sleep(0.1)
        self.daemon([tool("slurmctld"), "-D", "-i"])
        self.daemon([tool("slurmd"), "-D"])
        deadline = time.time() + 60
        while time.time() < deadline:
            state = subprocess.run([tool("sinfo"), "-h", "-o", "%T"], env=self.env,
                                   capture_output=True, text=True)
            if state.returncode == 0 and state.stdout.strip() == "idle":
                return
            time.sleep(0.5)
        raise RuntimeError("the Slurm node did not come up:\n" + self.logs())

    def daemon(self, command):
        self.processes.append(subprocess.Popen(command, env=self.env, stdout=subprocess.DEVNULL,
                                               stderr=subprocess.DEVNULL))

    def stop(self):
        for process in reversed(self.processes):
            process.terminate()
        for process in reversed(self.processes):
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()

    def logs(self):
        text = ""
        for log in ("slurmctld.log", "slurmd.log"):
            path = self.root / log
            if path.exists():
                text += "--- %s\n%s" % (log, "\n".join(path.read_text().splitlines()[-20:]))
        return text

    def run(self, *command, **kwargs):
        return subprocess.run([tool(command[0])] + list(command[1:]), env=self.env,
                              capture_output=True, text=True, **kwargs)

    def wait_for(self, job, limit=600):
        deadline = time.time() + limit
        while time.time() < deadline:
            queued = self.run("squeue", "-h", "-j", job, "-o", "%i")
            if queued.returncode == 0 and not queued.stdout.strip():
                return
            time.sleep(0.3)
        raise RuntimeError("job %s did not end in %d s\n%s" % (job, limit, self.logs()))


def document_blocks():
    text = (REPO / "docs" / "scheduling.md").read_text()
    return re.findall(r"^```sh\n(.*?)^```", text, flags=re.S | re.M)


def command_of(block, program, subcommand):
    """The first line of the block that runs `program subcommand`, as words."""
    for line in block.splitlines():
        words = shlex.split(line, comments=True)
        if words[:2] == [program, subcommand]:
            return words
    raise RuntimeError("docs/scheduling.md: no `%s %s` line in\n%s" % (program, subcommand, block))


FIGURES = "".join(
    '{"scene": {"rotation": {"axis": [1, %d, 3], "angle": %d}, "image": {"size": [320, 240]}}, '
    '"output": "fig_%02d.%s"}\n' % (k % 3, 20 + 11 * k, k, ("png", "pdf", "svg")[k % 3])
    for k in range(16))

failures = []


def expect(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED: " + what)


def check_cancelled(slurm, script, folder, reference, task_first, join, env, cwd, label):
    """Submits `script`, cancels its task 1 once `task_first` (one of that task's files) is
    written, and checks what is left, then the join."""
    for attempt in range(3):
        shutil.rmtree(cwd / folder, ignore_errors=True)
        submitted = slurm.run("sbatch", "--parsable", script, cwd=cwd)
        if submitted.returncode:
            raise RuntimeError("sbatch %s: %s" % (script, submitted.stderr))
        job = submitted.stdout.strip().split(";")[0]
        deadline = time.time() + 300
        polled = time.time()
        while not (cwd / folder / task_first).exists() and time.time() < deadline:
            time.sleep(0.005)
            if time.time() - polled > 1:  # the job ended without writing it (it failed)
                polled = time.time()
                queued = slurm.run("squeue", "-h", "-j", job, "-o", "%i")
                if queued.returncode == 0 and not queued.stdout.strip():
                    break
        slurm.run("scancel", job + "_1")
        slurm.wait_for(job)
        left = files_of(cwd / folder)
        if len(left) < len(reference):
            break
        print("%s: task 1 finished before it was cancelled; again (%d)" % (label, attempt + 1))
    expect(0 < len(left) < len(reference),
           "%s: cancelling task 1 left %d of %d files" % (label, len(left), len(reference)))
    whole = all(reference.get(name) == data for name, data in left.items())
    expect(whole, "%s: a file the cancelled run left is not whole" % label)
    joined = subprocess.run(join, cwd=cwd, env=env, capture_output=True, text=True)
    expect(joined.returncode == 0, "%s: the join failed: %s" % (label, joined.stderr))
    expect(files_of(cwd / folder) == reference,
           "%s: after the join, the files are not one run's" % label)
    print("%s: task 1 cancelled with %d of %d files written; the join completed them (%s)"
          % (label, len(left), len(reference), joined.stderr.strip()))


def main():
    missing = [name for name in ("munged", "slurmctld", "slurmd", "sbatch", "scancel", "squeue",
                                 "sinfo") if tool(name) is None]
    if missing:
        skip("Slurm or munge is not installed (%s missing; Debian: apt-get install slurm-wlm "
             "munge)" % ", ".join(missing))
    if os.geteuid() != 0:
        skip("slurmd runs jobs as their users and needs root; run as root")
    if slurm_version() < (23, 2) and not cgroups_mounted():
        skip("slurmd %d.%02d needs a cgroup file system under /sys/fs/cgroup and this system "
             "has none mounted (a chroot or container; 23.02 and later run without one)"
             % slurm_version())
    shutil.rmtree(WORK, ignore_errors=True)
    cwd = WORK / "jobs"
    cwd.mkdir(parents=True)
    bin_dir = WORK / "bin"
    bin_dir.mkdir()
    (bin_dir / "rotviz").symlink_to(ROTVIZ)
    slurm = Slurm(WORK / "slurm")
    # The jobs inherit this environment (sbatch's --export=ALL): `rotviz` is the build's.
    env = dict(slurm.env, PATH=str(bin_dir) + os.pathsep + os.environ.get("PATH", ""),
               SOURCE_DATE_EPOCH="1")
    env.pop("SLURM_ARRAY_TASK_ID", None)
    slurm.env = env
    blocks = document_blocks()
    scripts = next(b for b in blocks if "#SBATCH" in b)
    joins = next(b for b in blocks if "sbatch --wait" in b)
    subprocess.run(["bash", "-c", scripts], cwd=cwd, env=env, check=True)
    (cwd / "figures.jsonl").write_text(FIGURES)

    # One process's files, from the scripts' own command lines without their --shard, the
    # output folder `old` (a word, or the folder of a pattern) renamed `new`.
    def unsharded(words, new, old):
        out = []
        skip_next = False
        for w in words:
            if skip_next:
                skip_next = False
                continue
            if w == "--shard":
                skip_next = True
                continue
            out.append(new if w == old else new + w[len(old):] if w.startswith(old + "/") else w)
        return out

    frames_line = command_of(scripts, "rotviz", "animate")
    figures_line = command_of(scripts, "rotviz", "batch")
    subprocess.run(unsharded(frames_line, "ref", "out"), cwd=cwd, env=env, check=True)
    subprocess.run(unsharded(figures_line, "ref-figures", "figures"), cwd=cwd, env=env,
                   check=True)
    frames = files_of(cwd / "ref")
    figures = files_of(cwd / "ref-figures")
    expect(len(frames) == 120, "one process wrote %d frames, not 120" % len(frames))
    expect(len(figures) == 16, "one process wrote %d figures, not 16" % len(figures))

    try:
        slurm.start()  # inside: daemons that started before one failed are stopped too
        started = time.time()
        for script, folder, reference in (("frames.sbatch", "out", frames),
                                          ("figures.sbatch", "figures", figures)):
            done = slurm.run("sbatch", "--wait", script, cwd=cwd, timeout=900)
            expect(done.returncode == 0, "sbatch --wait %s: %s%s" % (script, done.stderr,
                                                                      slurm.logs()))
            expect(files_of(cwd / folder) == reference,
                   "%s: the four tasks' files are not one run's, byte for byte" % script)
            print("%s: four tasks wrote %d files, byte for byte one process's"
                  % (script, len(files_of(cwd / folder))))
        # Task 1 of four writes frames 1, 5, 9, ... and the list's lines 1, 5, 9, ...
        check_cancelled(slurm, "frames.sbatch", "out", frames, "f_0001.png",
                        command_of(joins, "rotviz", "animate"), env, cwd, "frames.sbatch")
        check_cancelled(slurm, "figures.sbatch", "figures", figures, "fig_01.pdf",
                        command_of(joins, "rotviz", "batch"), env, cwd, "figures.sbatch")
        print("on Slurm in %.1f s" % (time.time() - started))
    finally:
        slurm.stop()
    if failures:
        print("%d failed" % len(failures))
        sys.exit(1)
    print("passed")


if __name__ == "__main__":
    main()
