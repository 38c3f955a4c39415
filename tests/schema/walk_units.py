#!/usr/bin/python3
"""Walks every dataset and attribute of greenpack HDF5 files with h5py (not greenpack's reader)
and fails on a number without a unit or a string that is not variable-length UTF-8.

Units (docs/FORMAT.md, "Units and strings"): a dataset has a string attribute `unit`; an
attribute NAME of a group has a string attribute NAME_unit beside it.
Usage: walk_units.py FILE.h5 ...; prints each defect, exit status 1 if there is one."""
import sys

import h5py

defects = []


def is_utf8_vlen(dtype):
    info = h5py.check_string_dtype(dtype)
    return info is not None and info.encoding == "utf-8" and info.length is None


def check_string(where, dtype, value):
    if dtype.kind in ("S", "U", "O") or h5py.check_string_dtype(dtype) is not None:
        if not is_utf8_vlen(dtype):
            defects.append(f"{where}: string is not variable-length UTF-8 ({dtype})")
        elif not isinstance(value, str) and not (hasattr(value, "dtype") and value.dtype == object):
            defects.append(f"{where}: h5py returns {type(value).__name__}, not str")


def check_attributes(path, obj, is_dataset):
    names = set(obj.attrs.keys())
    for name in names:
        attr_id = obj.attrs.get_id(name)
        value = obj.attrs[name]
        check_string(f"{path} @{name}", attr_id.dtype, value)
        if name == "unit" or name.endswith("_unit"):
            if not isinstance(value, str) or not value:
                defects.append(f"{path} @{name}: a unit must be a non-empty str")
            continue
        if name + "_unit" not in names:
            defects.append(f"{path} @{name}: attribute without a unit ({name}_unit)")
    if is_dataset and "unit" not in names:
        defects.append(f"{path}: dataset without a unit")


def walk(file_name):
    with h5py.File(file_name, "r") as f:
        def visit(name, obj):
            where = f"{file_name}:/{name}"
            if isinstance(obj, h5py.Dataset):
                value = obj[()] if obj.shape == () else (obj[0] if obj.size else None)
                if value is not None and h5py.check_string_dtype(obj.dtype) is not None:
                    value = obj.asstr()[()] if obj.shape == () else obj.asstr()[0]
                    if not is_utf8_vlen(obj.dtype):
                        defects.append(f"{where}: string dataset is not variable-length UTF-8 ({obj.dtype})")
                check_attributes(where, obj, True)
            else:
                check_attributes(where, obj, False)
        check_attributes(f"{file_name}:/", f, False)
        f.visititems(visit)


for file_name in sys.argv[1:]:
    walk(file_name)
for d in defects[:40]:
    print(d)
if defects:
    print(f"{len(defects)} defects in {len(sys.argv) - 1} files")
    sys.exit(1)
print(f"every dataset and attribute of {len(sys.argv) - 1} files has a unit; every string is UTF-8")
