"""The C ABI (libfdcc.so) through ctypes, for comparing the Python module
with it. The structs are read from include/fdcc/fdcc.h (the header the C
library is built with), so this file states no layout of its own."""

from __future__ import annotations

import ctypes
import os
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HEADER = ROOT / "include" / "fdcc" / "fdcc.h"

_TYPES = {
    "double": ctypes.c_double,
    "int32_t": ctypes.c_int32,
    "uint32_t": ctypes.c_uint32,
    "size_t": ctypes.c_size_t,
}


def _struct(name: str, known: dict) -> type:
    text = HEADER.read_text()
    end = text.find("} " + name + ";")
    start = text.rfind("typedef struct {", 0, end)
    if end < 0 or start < 0:
        raise RuntimeError(f"{name} not found in {HEADER}")
    body = re.sub(r"/\*.*?\*/", "", text[start + len("typedef struct {"):end], flags=re.S)
    fields = []
    for line in body.split(";"):
        line = line.strip()
        if not line:
            continue
        f = re.fullmatch(r"(\w+)\s+(\w+)(?:\[(\d+)\])?", line)
        if f is None:
            raise RuntimeError(f"cannot read the field `{line}` of {name}")
        ctype = _TYPES.get(f.group(1)) or known[f.group(1)]
        if f.group(3):
            ctype = ctype * int(f.group(3))
        fields.append((f.group(2), ctype))
    return type(name, (ctypes.Structure,), {"_fields_": fields})


Pose = _struct("fdcc_pose", {})
Params = _struct("fdcc_params", {"fdcc_pose": Pose})
Wrench = _struct("fdcc_wrench", {})
State = _struct("fdcc_state", {"fdcc_pose": Pose})


def library_path() -> Path:
    """FDCC_LIBRARY, else the CMake builds' libfdcc.so."""
    env = os.environ.get("FDCC_LIBRARY")
    if env:
        return Path(env)
    for build in ("build/ci", "build/dev", "build"):
        p = ROOT / build / "libfdcc.so"
        if p.exists():
            return p
    raise RuntimeError(
        "libfdcc.so not found: build it (cmake -S . -B build/dev && cmake --build build/dev) "
        "or set FDCC_LIBRARY"
    )


class CAbi:
    """The few calls the comparison needs, with their statuses."""

    def __init__(self, path: Path | None = None):
        lib = ctypes.CDLL(str(path or library_path()))
        d, p, sz, i32 = ctypes.POINTER(ctypes.c_double), ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int32
        sig = {
            "fdcc_params_default": ([], Params),
            "fdcc_params_set": ([ctypes.POINTER(Params), ctypes.c_char_p, ctypes.c_double], i32),
            "fdcc_model_from_urdf": ([ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.POINTER(p)], i32),
            "fdcc_model_free": ([p], None),
            "fdcc_controller_new": ([p, ctypes.c_char_p, ctypes.c_char_p, ctypes.POINTER(Params), ctypes.POINTER(p)], i32),
            "fdcc_controller_free": ([p], None),
            "fdcc_controller_reset": ([p, d, sz], i32),
            "fdcc_controller_set_state": ([p, d, d, sz], i32),
            "fdcc_controller_set_posture": ([p, d, sz], i32),
            "fdcc_controller_set_param": ([p, ctypes.c_char_p, ctypes.c_double], i32),
            "fdcc_controller_set_target_pose": ([p, ctypes.POINTER(Pose)], i32),
            "fdcc_controller_set_target_wrench": ([p, ctypes.POINTER(Wrench)], i32),
            "fdcc_controller_set_target_twist": ([p, d, i32], i32),
            "fdcc_controller_tare": ([p], i32),
            "fdcc_controller_update": ([p, d, sz, ctypes.POINTER(Wrench), ctypes.c_double, d, d], i32),
            "fdcc_controller_command": ([p, d, d, sz], i32),
            "fdcc_controller_state": ([p, ctypes.POINTER(State)], i32),
            "fdcc_controller_stabilizer": ([p, d, d], i32),
            "fdcc_last_error": ([], ctypes.c_char_p),
        }
        for name, (args, res) in sig.items():
            f = getattr(lib, name)
            f.argtypes, f.restype = args, res
        self.lib = lib

    def error(self) -> str:
        return self.lib.fdcc_last_error().decode()


def doubles(values) -> ctypes.Array:
    values = list(values)
    return (ctypes.c_double * len(values))(*values)


def wrench(w) -> Wrench:
    return Wrench((ctypes.c_double * 3)(*w[:3]), (ctypes.c_double * 3)(*w[3:]))


def pose(position, quaternion) -> Pose:
    return Pose((ctypes.c_double * 3)(*position), (ctypes.c_double * 4)(*quaternion))
