#!/usr/bin/env python3
"""Checks that no library depends upward, from CMake's own target graph.

Usage: scripts/check_layers.py BUILD_DIR   (runs `cmake --graphviz` there, prints the direct
dependencies of every dronebee library in layer order, exits 1 on an edge that points up).
The order is docs/ARCHITECTURE.md's; a library that is not listed is an error too, so a new
folder has to say where it sits.
"""
import pathlib
import re
import subprocess
import sys
import tempfile

LAYERS = [  # bottom first; a library may depend only on libraries before it
    "dronebee_bt", "dronebee_config", "dronebee_services", "dronebee_description",
    "dronebee_leaf_support", "dronebee_control", "dronebee_slam", "dronebee_estimation",
    "dronebee_perception_ffd", "dronebee_perception",
    "dronebee_sim", "dronebee_planning", "dronebee_actions", "dronebee_conditions", "dronebee_runtime",
    "dronebee_runtime_sim", "dronebee_experiments", "dronebee_ros", "dronebee_ros_sim_telemetry",
]
NOT_LAYERS = ("dronebee_warnings", "dronebee_ros1", "dronebee_msgs", "dronebee_fuzz_targets")
# Executables with a rule of their own: the onboard binary never links the simulator.
NEVER = {"dronebee_mission_node": {"dronebee_sim", "dronebee_runtime_sim"}, "dronebee_sim_node": set()}


def main() -> int:
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build")
    with tempfile.TemporaryDirectory() as tmp:
        dot = pathlib.Path(tmp) / "deps.dot"
        subprocess.run(["cmake", f"--graphviz={dot}", str(build)], check=True, stdout=subprocess.DEVNULL)
        text = dot.read_text()
    names = dict(re.findall(r'"(node\d+)" \[ label = "([^"]+)"', text))
    edges = re.findall(r'"(node\d+)" -> "(node\d+)"', text)
    deps = {}
    for a, b in edges:
        la, lb = names.get(a, ""), names.get(b, "")
        if la.startswith("dronebee_") and lb.startswith("dronebee_") and not la.startswith(NOT_LAYERS) \
                and not lb.startswith(NOT_LAYERS):
            deps.setdefault(la, set()).add(lb)
    bad = []

    def closure(lib, seen=None):
        seen = set() if seen is None else seen
        for d in deps.get(lib, ()):
            if d not in seen:
                seen.add(d)
                closure(d, seen)
        return seen

    for exe, forbidden in NEVER.items():
        for d in sorted(closure(exe) & forbidden):
            bad.append(f"{exe} links {d}")
        deps.pop(exe, None)
    for lib in sorted(set(deps) | {d for ds in deps.values() for d in ds}):
        if lib not in LAYERS:
            bad.append(f"{lib}: not in scripts/check_layers.py's LAYERS (say where it sits)")
    for lib in LAYERS:
        below = sorted(deps.get(lib, ()), key=lambda d: LAYERS.index(d) if d in LAYERS else 99)
        print(f"{lib:28s} -> {', '.join(below) if below else '-'}")
        for d in below:
            if d in LAYERS and LAYERS.index(d) > LAYERS.index(lib):
                bad.append(f"{lib} depends upward on {d}")
    for b in bad:
        print("layers: " + b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
