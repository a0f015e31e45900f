#!/usr/bin/python3
"""Writes the points of one body from a points file (the nodal-beam reference of the spatial
four-bar recovers the follower alone: one stress file holds either the nodal method or the modal
ones, so its points must all lie on the nodal beam).

    body_points.py POINTS.toml BODY -o OUT.toml
"""
import argparse
import sys
import tomllib


def value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"%s"' % v.replace("\\", "\\\\").replace('"', '\\"')
    if isinstance(v, list):
        return "[" + ", ".join(value(x) for x in v) + "]"
    return repr(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("points")
    ap.add_argument("body")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    with open(a.points, "rb") as f:
        points = [p for p in tomllib.load(f).get("points", []) if p.get("body") == a.body]
    if not points:
        sys.exit("%s: no points on body '%s'" % (a.points, a.body))
    with open(a.output, "w") as out:
        out.write("# The points of body '%s' from %s.\n" % (a.body, a.points))
        for p in points:
            out.write("\n[[points]]\n" + "".join("%s = %s\n" % (k, value(v)) for k, v in p.items()))


if __name__ == "__main__":
    main()
