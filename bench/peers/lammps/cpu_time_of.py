#!/usr/bin/env python3
"""Run a command; afterwards print 'own_cpu_s wall_s machine_busy_s' to fd 3.

own_cpu_s: user + system CPU seconds of the command and all its waited-for
descendants (mpirun's ranks included); machine_busy_s: busy CPU seconds of
the whole machine over the same interval (/proc/stat, all CPUs).  Their
difference is CPU work done by *other* processes during the run.  Stdlib only.
"""
import os
import resource
import subprocess
import sys
import time


def machine_busy_s():
    with open("/proc/stat") as fh:
        f = fh.readline().split()[1:]
    v = [int(x) for x in f]
    busy = v[0] + v[1] + v[2] + v[5] + v[6] + (v[7] if len(v) > 7 else 0)
    return busy / os.sysconf("SC_CLK_TCK")


if __name__ == "__main__":
    b0, t0 = machine_busy_s(), time.time()
    rc = subprocess.run(sys.argv[1:]).returncode
    t1, b1 = time.time(), machine_busy_s()
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    with os.fdopen(3, "w") as out:
        out.write(f"{ru.ru_utime + ru.ru_stime:.2f} {t1 - t0:.2f} {b1 - b0:.2f}\n")
    sys.exit(rc)
