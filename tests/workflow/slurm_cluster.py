"""TEST ONLY: a private single-node SLURM cluster (munged, slurmctld, slurmd from Debian's
munge, slurmctld, slurmd, slurm-client) in a temporary folder, on free ports, started by a
test and stopped after it. No accounting daemon: Snakemake 7.21's executor falls back from
sacct to scontrol for job states, and submits without an account when it can guess none."""
import os
import shutil
import socket
import subprocess
import time
from pathlib import Path

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "scontrol")


def missing():
    """Why a cluster cannot be started here (None when it can)."""
    absent = [d for d in DAEMONS if not shutil.which(d, path="/usr/sbin:/usr/bin")]
    if absent:
        return f"{', '.join(absent)} not installed (Debian: munge slurmctld slurmd slurm-client)"
    if os.geteuid() != 0:
        return "slurmd must run as root to start jobs"
    return None


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _conf(d, host, memory_mb):
    return f"""ClusterName=finepacktest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={d}/munge.socket
CredType=cred/munge
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/slurmctld.log
SlurmdLogFile={d}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName={host} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} RealMemory={memory_mb} State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
"""


class Cluster:
    """with Cluster(tmp) as env: ... (env: os.environ with SLURM_CONF for the clients)."""

    def __init__(self, directory, memory_mb=4000):
        self.d = Path(directory)
        self.memory_mb = memory_mb
        self.procs = []

    def __enter__(self):
        d = self.d
        for sub in ("state", "spool"):
            (d / sub).mkdir(parents=True)
        key = d / "munge.key"
        key.write_bytes(os.urandom(128))
        key.chmod(0o600)
        host = socket.gethostname().split(".")[0]
        (d / "slurm.conf").write_text(_conf(d, host, self.memory_mb))
        self.env = dict(os.environ, SLURM_CONF=str(d / "slurm.conf"),
                        USER=os.environ.get("USER", "root"))
        self._start(["munged", "-F", "-f", f"--socket={d}/munge.socket", f"--key-file={key}",
                     f"--log-file={d}/munged.log", f"--pid-file={d}/munged.pid",
                     f"--seed-file={d}/munged.seed"], "munged.out")
        self._wait(lambda: (d / "munge.socket").exists(), "munged's socket")
        self._start(["slurmctld", "-D", "-i"], "slurmctld.out")
        self._start(["slurmd", "-D", "-N", host], "slurmd.out")
        self._wait(lambda: "idle" in self.run("sinfo", "-h", "-o", "%T").stdout, "an idle node")
        return self.env

    def run(self, *cmd):
        return subprocess.run(cmd, env=self.env, capture_output=True, text=True)

    def _start(self, cmd, out):
        self.procs.append(subprocess.Popen(cmd, env=self.env, stdout=open(self.d / out, "w"),
                                           stderr=subprocess.STDOUT))

    def _wait(self, ready, what, timeout=60):
        deadline = time.monotonic() + timeout
        while not ready():
            if time.monotonic() > deadline or any(p.poll() is not None for p in self.procs):
                logs = "".join(f"\n--- {f.name}\n{f.read_text()[-2000:]}" for f in self.d.glob("*.log"))
                self.__exit__(None, None, None)
                raise RuntimeError(f"test cluster: no {what}{logs}")
            time.sleep(0.5)

    def __exit__(self, *exc):
        self.run("scancel", "--full", "--user", self.env["USER"])
        for p in reversed(self.procs):  # slurmd, slurmctld, then munged
            p.terminate()
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self.procs = []
