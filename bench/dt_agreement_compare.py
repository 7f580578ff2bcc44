#!/usr/bin/python3
"""Compares the drum's statistics at each time step tried (run.dt = auto or
a number) with dt = 1e-5 s (bench/run_dt_agreement.sh's files
BED_dt_DT.txt): per bed and measure, the mean over the seeds at each dt with
its standard error (sd / sqrt(seeds)), and the paired difference
dt - 1e-5 (same seed, same bed) with its standard error and |difference| / se. With independent seeds, |d| / se < 1 holds 68 % of the time
for a time step that changes nothing, < 2 95 % of the time.

    /usr/bin/python3 bench/dt_agreement_compare.py OUTDIR [OUT.md]
"""
import glob
import math
import os
import re
import sys

LINE = re.compile(r"seed (\d+): mean KE (\S+) J, z_h (\S+) mm, z_l (\S+) mm, Q (\S+) \+- (\S+) 1/s")
DT = re.compile(r"dt (\S+) s \((\S+)\)")
MEASURES = [("KE [mJ]", 1e3), ("z_h [mm]", 1.0), ("z_l [mm]", 1.0), ("Q transport [1/s]", 1.0)]


def read(path):
    seeds, dt, throughput = {}, None, None
    for line in open(path):
        m = LINE.match(line)
        if m:
            seeds[int(m.group(1))] = [float(m.group(k)) for k in (2, 3, 4, 5)]
        elif line.startswith("drum-2400") and DT.search(line):
            dt = float(DT.search(line).group(1))
        elif line.startswith("throughput:"):
            throughput = float(line.split()[1])
    return seeds, dt, throughput


def mean_se(values):
    n = len(values)
    m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else math.inf
    return m, sd / math.sqrt(n)


def main():
    out_dir = sys.argv[1]
    lines = []
    for bed, title in (("mono", "monodisperse, lattice fill"), ("poly", "spread 0.05, poured")):
        reference = f"{out_dir}/{bed}_dt_1e-5.txt"
        if not os.path.exists(reference):
            continue
        ref, dt_ref, tp_ref = read(reference)
        tried = sorted(p for p in glob.glob(f"{out_dir}/{bed}_dt_*.txt") if p != reference)
        for path in tried:
            label = path[len(f"{out_dir}/{bed}_dt_"):-len(".txt")]
            new, dt_new, tp_new = read(path)
            common = sorted(set(ref) & set(new))
            if len(common) < 2:
                continue
            lines.append(f"### drum-2400, {title}: dt = {dt_new:.4g} s ({label}) against {dt_ref:.4g} s, "
                         f"{len(common)} paired seeds")
            lines.append("")
            lines.append(f"| measure | dt = 1e-5 s | dt = {dt_new:.4g} s | difference (paired) | abs(d) / se |")
            lines.append("|---|---|---|---|---|")
            for k, (name, scale) in enumerate(MEASURES):
                a = [ref[s][k] * scale for s in common]
                b = [new[s][k] * scale for s in common]
                ma, sa = mean_se(a)
                mb, sb = mean_se(b)
                md, sd = mean_se([y - x for x, y in zip(a, b)])
                lines.append(f"| {name} | {ma:.4g} ± {sa:.2g} | {mb:.4g} ± {sb:.2g} | {md:+.3g} ± {sd:.2g} | "
                             f"{abs(md) / sd:.2f} |")
            if tp_ref and tp_new:
                lines.append("")
                lines.append(f"Vibration cost: {tp_ref:.3g} grain·s per core-hour at 1e-5 s, {tp_new:.3g} at "
                             f"{dt_new:.4g} s ({tp_new / tp_ref:.2f}x).")
            lines.append("")
    text = "\n".join(lines)
    print(text)
    if len(sys.argv) > 2:
        open(sys.argv[2], "w").write(text + "\n")


if __name__ == "__main__":
    main()
