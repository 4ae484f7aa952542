#!/usr/bin/python3
"""Writes the HDF5 files of the bad-input corpus (tests/cli/bad_input/cases.tsv) into the folder given, with
h5py as an outside tool would: its default string kinds, other dtypes, lying shapes, foreign layouts."""
import sys

import h5py
import numpy as np

OUT = sys.argv[1]
GOOD = np.array([[0.5, 0.5, 0.5], [2.0, 1.0, 1.0], [1.0, 3.0, 2.0], [3.5, 3.5, 3.5]])


def packing(name, positions=GOOD, box=5.0, strings="vlen", **root):
    """A packing as a third party writes one; root overrides or adds root attributes (None deletes)."""
    with h5py.File(f"{OUT}/{name}", "w") as f:
        attrs = dict(format="granpack-packing", format_version=1, n=len(GOOD if positions is None else positions), boundary="periodic",
                     box_side=box, diameter=1.0)
        attrs.update(root)
        for k, v in attrs.items():
            if v is None:
                continue
            if isinstance(v, str) and strings == "fixed":
                v = np.bytes_(v)
            f.attrs[k] = v
        if positions is not None:
            f.create_dataset("positions", data=positions)
        f.create_group("provenance").attrs["generator"] = "h5py"
        f.create_group("summary")


packing("h5py_vlen.h5")                       # h5py's default: variable-length UTF-8 strings
packing("h5py_fixed.h5", strings="fixed")     # np.bytes_: fixed-length ASCII, NULL-padded
with h5py.File(f"{OUT}/h5py_kinds.h5", "w") as f:   # every other string kind in one file
    f.attrs["format"] = np.array("granpack-packing", dtype=h5py.string_dtype("utf-8", 40))
    f.attrs["format_version"] = np.int32(1)
    f.attrs["n"] = np.uint64(len(GOOD))
    f.attrs["boundary"] = np.array("periodic", dtype=h5py.string_dtype("ascii"))
    f.attrs["box_side"] = 5.0
    f.attrs["list"] = [1.0, 2.0, 3.0]          # not scalar: not part of the schema, skipped
    f.attrs["pair"] = np.array((1, 2.0), dtype=[("a", "i4"), ("b", "f8")])  # compound: skipped
    f.create_dataset("positions", data=GOOD)
    f.create_group("provenance").attrs["generator"] = np.bytes_("kinds")
with h5py.File(f"{OUT}/gzip.h5", "w") as f:   # compressed chunks must keep reading
    for k, v in dict(format="granpack-packing", format_version=1, n=len(GOOD), boundary="periodic",
                     box_side=5.0).items():
        f.attrs[k] = v
    f.create_dataset("positions", data=GOOD, chunks=(2, 3), compression="gzip")

packing("version99.h5", format_version=99)
packing("version_string.h5", format_version="1")
packing("int32.h5", positions=(GOOD * 2).astype(np.int32))
packing("float32.h5", positions=GOOD.astype(np.float32))
packing("two_columns.h5", positions=GOOD[:, :2].copy(), n=4)
packing("n_disagrees.h5", n=7)
packing("nan.h5", positions=np.array([[0.5, 0.5, 0.5], [np.nan, 1, 1], [1, 3, 2]]))
packing("far.h5", positions=np.array([[0.0, 0.0, 0.0], [1e200, 0, 0], [1e308, 1e308, 1e308]]), box=None,
        boundary="bounded")
packing("tiny_box.h5", positions=GOOD * 1e-301, box=5e-301)
packing("no_box_side.h5", box=None)
packing("no_boundary.h5", boundary=None)
packing("no_positions.h5", positions=None)
# A 2 KB file that declares 10^8 x 3 positions, contiguous and unwritten, then chunked and compressed.
with h5py.File(f"{OUT}/huge_declared.h5", "w") as f:
    for k, v in dict(format="granpack-packing", format_version=1, n=10**8, boundary="bounded").items():
        f.attrs[k] = v
    f.create_dataset("positions", shape=(10**8, 3), dtype="f8")
with h5py.File(f"{OUT}/huge_chunked.h5", "w") as f:
    for k, v in dict(format="granpack-packing", format_version=1, n=10**8, boundary="bounded").items():
        f.attrs[k] = v
    f.create_dataset("positions", shape=(10**8, 3), dtype="f8", chunks=(10**5, 3), compression="gzip")
# Data stored in another file: never followed.
GOOD.tofile(f"{OUT}/outside.bin")
with h5py.File(f"{OUT}/external.h5", "w") as f:
    for k, v in dict(format="granpack-packing", format_version=1, n=4, boundary="periodic", box_side=5.0).items():
        f.attrs[k] = v
    f.create_dataset("positions", shape=(4, 3), dtype="<f8", external=[("outside.bin", 0, GOOD.nbytes)])
# Foreign files: an HDF5 file of someone else's, and one whose format is not a scalar.
with h5py.File(f"{OUT}/foreign.h5", "w") as f:
    f.attrs["title"] = "someone else's data"
    f.attrs["matrix"] = np.eye(3)
    f.create_dataset("x", data=np.arange(10))
packing("format_array.h5", format=["granpack-packing", "granpack-packing"])
