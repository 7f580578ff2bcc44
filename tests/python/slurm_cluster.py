"""A one-node Slurm cluster for a test: munged, slurmctld and slurmd started
in a private directory (their own key, socket, ports, state and logs), as
the user running the test, and stopped afterwards. Nothing in /etc is used
or changed: clients find the cluster through SLURM_CONF."""
import contextlib
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time

DAEMONS = ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "sinfo", "scontrol", "scancel", "squeue")


def missing_tools():
    """The daemons and commands this cluster needs that are not installed."""
    found = lambda name: shutil.which(name) or os.path.exists("/usr/sbin/" + name)
    return [name for name in DAEMONS if not found(name)]


def tool(name):
    return shutil.which(name) or "/usr/sbin/" + name


def free_ports(count):
    """Ports free now, all different (held open together while chosen)."""
    sockets = [socket.socket() for _ in range(count)]
    try:
        for s in sockets:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def node_line(node):
    """The node as slurmd detects it (CPUs, sockets, memory): a node declared
    bigger than it is would be drained."""
    out = subprocess.run([tool("slurmd"), "-C"], capture_output=True, text=True, check=True).stdout
    fields = [f for f in out.splitlines()[0].split() if not f.startswith("NodeName=")]
    return f"NodeName={node} NodeAddr=127.0.0.1 " + " ".join(fields) + " State=UNKNOWN"


def config(root, host, user):
    ctld_port, slurmd_port = free_ports(2)
    return "\n".join([
        "ClusterName=drumsegtest",
        f"SlurmctldHost={host}(127.0.0.1)",
        f"SlurmctldPort={ctld_port}", f"SlurmdPort={slurmd_port}",
        f"SlurmUser={user}", f"SlurmdUser={user}",
        "AuthType=auth/munge", "CredType=cred/munge", f"AuthInfo=socket={root}/munge/socket",
        f"StateSaveLocation={root}/state", f"SlurmdSpoolDir={root}/spool",
        f"SlurmctldPidFile={root}/slurmctld.pid", f"SlurmdPidFile={root}/slurmd.pid",
        f"SlurmctldLogFile={root}/slurmctld.log", f"SlurmdLogFile={root}/slurmd.log",
        # No systemd or cgroups needed: processes tracked by their parents.
        "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
        "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core",
        "JobAcctGatherType=jobacct_gather/none", "AccountingStorageType=accounting_storage/none",
        "JobCompType=jobcomp/none", "MpiDefault=none", "SwitchType=switch/none", "ReturnToService=2",
        node_line(host),
        "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP", ""])


def failure(what, logs):
    """What went wrong, with the end of each daemon's log."""
    tails = "\n".join(f"--- {log}:\n" + open(log).read()[-1500:] for log in logs if os.path.exists(log))
    return RuntimeError(f"{what}\n{tails}")


def wait_for(what, ready, timeout, logs):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if ready():
            return
        time.sleep(0.2)
    raise failure(f"{what} within {timeout} s", logs)


def running(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def stop(pid_file):
    with contextlib.suppress(OSError, ValueError):
        pid = int(open(pid_file).read())
        os.kill(pid, signal.SIGTERM)
        for _ in range(100):  # up to 10 s
            if not running(pid):
                return
            time.sleep(0.1)
        os.kill(pid, signal.SIGKILL)


@contextlib.contextmanager
def cluster():
    """Starts the cluster in a new directory under /tmp (short: munge's socket
    path must fit 108 bytes) and yields the environment its clients need
    (SLURM_CONF). Raises RuntimeError, with the daemons' logs, when it does
    not come up. On the way out every job is cancelled and waited for before
    the daemons stop (a job step outlives slurmd), then the directory goes."""
    root = tempfile.mkdtemp(prefix="drumseg-slurm-", dir="/tmp")
    os.makedirs(root + "/munge", mode=0o700)
    os.makedirs(root + "/state")
    os.makedirs(root + "/spool")
    host = socket.gethostname().split(".")[0]
    user = subprocess.run(["id", "-un"], capture_output=True, text=True, check=True).stdout.strip()
    conf = root + "/slurm.conf"
    env = dict(os.environ, SLURM_CONF=conf)
    munge = root + "/munge"
    logs = [root + "/start.err", munge + "/munged.log", root + "/slurmctld.log", root + "/slurmd.log"]

    def start(*cmd):
        # The daemons fork and keep no pipe of ours: a captured stdout would wait for them.
        with open(logs[0], "a") as err:
            if subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=err).returncode != 0:
                raise failure(f"{os.path.basename(cmd[0])} did not start", logs)

    try:
        try:
            with open(conf, "w") as f:
                f.write(config(root, host, user))
        except subprocess.CalledProcessError as e:
            raise failure(f"slurmd -C failed: {e.stderr}", logs)
        start(tool("mungekey"), "--create", f"--keyfile={munge}/munge.key")
        start(tool("munged"), "--force", f"--key-file={munge}/munge.key", f"--socket={munge}/socket",
              f"--pid-file={munge}/munged.pid", f"--log-file={munge}/munged.log", f"--seed-file={munge}/seed")
        start(tool("slurmctld"), "-i")
        start(tool("slurmd"), "-N", host)
        idle = lambda: "idle" in subprocess.run([tool("sinfo"), "-h", "-o", "%T"], env=env, capture_output=True,
                                                text=True).stdout
        wait_for("the node did not come up idle", idle, 60, logs)
        yield env
    finally:
        quiet = dict(env=env, capture_output=True, timeout=30)
        with contextlib.suppress(subprocess.SubprocessError, OSError, RuntimeError):
            subprocess.run([tool("scancel"), "--full", f"--user={user}"], **quiet)
            wait_for("the jobs did not end", lambda: not subprocess.run(
                [tool("squeue"), "-h", "-o", "%i"], env=env, capture_output=True, text=True).stdout.strip(), 30, logs)
        with contextlib.suppress(subprocess.SubprocessError, OSError):
            subprocess.run([tool("scontrol"), "shutdown"], **quiet)
        stop(root + "/slurmd.pid")
        stop(root + "/slurmctld.pid")
        stop(munge + "/munged.pid")
        shutil.rmtree(root, ignore_errors=True)
