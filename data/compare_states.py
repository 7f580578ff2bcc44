"""Checks that a rewritten state (data/seal_states.sh) holds what the old
one held: every dataset with the same values, every attribute of every
group and dataset with the same value (the slots' step, time, seq, ...),
and every /parameters key (in attributes and in each slot's key/value
text) as before; the rewritten one may add keys, must carry the digest,
and may differ only in the file-format and writer-version attributes.
Exit 1 naming the first difference.

    /usr/bin/python3 data/compare_states.py OLD.h5 NEW.h5
"""
import sys
import h5py
import numpy as np

ALLOWED = {("/", "drumseg_format"), ("/h5md/creator", "version")}


def text(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray) and v.dtype.kind in "SO":
        return [text(x) for x in v.ravel()]
    return v


def pairs(blob):  # a slot's config: key NUL value NUL ...
    words = bytes(blob.ravel()).rstrip(b"\0").split(b"\0")
    return dict(zip(words[0::2], words[1::2]))


def main(old_path, new_path):
    old, new = h5py.File(old_path, "r"), h5py.File(new_path, "r")
    objects = ["/"]
    old.visit(lambda n: objects.append("/" + n))
    for name in objects:
        if name not in new:
            sys.exit(f"{old_path}: {name} is missing from the rewritten state")
        o, n = old[name], new[name]
        if isinstance(o, h5py.Dataset):
            if name.endswith("/parameters"):  # the rewritten one spells out the defaults too
                was, now = pairs(o[()]), pairs(n[()])
                if any(now.get(k) != v for k, v in was.items()):
                    sys.exit(f"{old_path}: {name} differs in the rewritten state")
            elif not np.array_equal(o[()], n[()]):
                sys.exit(f"{old_path}: {name} differs in the rewritten state")
        for key, value in o.attrs.items():
            if (name, key) in ALLOWED:
                continue
            if key not in n.attrs:
                sys.exit(f"{old_path}: attribute {key} of {name} is missing from the rewritten state")
            a, b = text(value), text(n.attrs[key])
            same = np.array_equal(a, b) if not isinstance(a, (str, list)) else a == b
            if not same:
                sys.exit(f"{old_path}: attribute {key} of {name} differs ({a} -> {b})")
    if "drumseg.digest" not in new["parameters"].attrs:
        sys.exit(f"{new_path}: the rewritten state has no digest")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
