"""index.csv of a folder of shipped states (data/ship_states.sh): one line per
state under DIR and DIR/in_progress, with its simulated time, the duration
its run was going to, its grains and who made it.

    /usr/bin/python3 data/states_index.py DIR > DIR/index.csv
"""
import glob, os, sys, h5py
top = sys.argv[1]
print("state,complete,t_s,run_duration_s,grains,made_by")
for path in sorted(glob.glob(os.path.join(top, "*.h5")) + glob.glob(os.path.join(top, "in_progress", "*.h5"))):
    with h5py.File(path, "r") as f:
        slots = [g for g in f["checkpoint"].values() if int(g.attrs["seq"]) >= 0]
        newest = max(slots, key=lambda g: int(g.attrs["seq"]))
        p = f["parameters"].attrs
        text = lambda k: (p[k].decode() if isinstance(p[k], bytes) else str(p[k])) if k in p else ""
        grains = int(text("light.count")) + int(text("heavy.count"))
        print(f'{os.path.relpath(path, top)},{int("in_progress" not in path)},{float(newest.attrs["time"]):.3f},'
              f'{text("run.duration")},{grains},"{text("state.made_by")}"')
