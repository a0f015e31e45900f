#!/usr/bin/env python3
"""Inputs of the four-bar with nodal-beam coupler and follower at N elements per link.

usage: fourbar_nodal_inputs.py N OUT_DIR [SCENE]

Writes OUT_DIR/{coupler.toml, follower.toml, scene.toml, points.toml} from the pipeline's own
files (pipelines/fourbar/): the link models with `elements = N` (pin C and its bearing mass at node
N + 1), the scene with both links as `type = "nodal_beam"` (same damping ratio, now the
stiffness-proportional ratio at each link's first mode), and the midspan points on element N/2
(its second node is the midspan node). Everything else is copied unchanged, so the nodal run
models exactly the paper's four-bar of the modal runs.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
FOURBAR = os.path.join(HERE, "..", "pipelines", "fourbar")


def substitute(text, pattern, repl, count, what):
    new, n = re.subn(pattern, repl, text, flags=re.M)
    if n != count:
        sys.exit(f"fourbar_nodal_inputs.py: expected {count} {what} in the pipeline inputs, found {n}")
    return new


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    n = int(sys.argv[1])
    if n < 2 or n % 2:
        sys.exit("fourbar_nodal_inputs.py: N must be even (the midspan must be a node)")
    out = sys.argv[2]
    scene_path = sys.argv[3] if len(sys.argv) == 4 else os.path.join(FOURBAR, "scene.toml")
    os.makedirs(out, exist_ok=True)
    last = n + 1
    for link in ("coupler", "follower"):
        with open(os.path.join(FOURBAR, link + ".toml")) as f:
            text = f.read()
        text = substitute(text, r"elements = 20 \}", f"elements = {n} }}", 1, "mesh lines")
        text = re.sub(r"^node = 21$", f"node = {last}", text, flags=re.M)
        text = re.sub(r"load_nodes = \[1, 21\]", f"load_nodes = [1, {last}]", text)
        with open(os.path.join(out, link + ".toml"), "w") as f:
            f.write(text)
    with open(scene_path) as f:
        scene = f.read()
    for link in ("coupler", "follower"):
        scene = substitute(scene, rf'^type = "flexible"\nmodes_file = "[^"]*/{link}/modes\.h5"\nmodes_used = \d+\n',
                           f'type = "nodal_beam"\nmodel = "{link}.toml"\n', 1, f"flexible {link} bodies")
    scene = substitute(scene, r"^node([12]) = 21$", rf"node\g<1> = {last}", 2, "joint C nodes")
    with open(os.path.join(out, "scene.toml"), "w") as f:
        f.write(scene)
    with open(os.path.join(FOURBAR, "points.toml")) as f:
        points = f.read()
    points = substitute(points, r"^element = 10$", f"element = {n // 2}", 2, "midspan points")
    with open(os.path.join(out, "points.toml"), "w") as f:
        f.write(points)


if __name__ == "__main__":
    main()
