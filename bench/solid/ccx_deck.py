"""CalculiX decks and results for bench/solid_modes.sh: the conrod of conrod.toml solved by ccx
with the same mesh, material and supports, and the same linear algebra as flexstress-fea:
*FREQUENCY for the lowest modes, then one *GREEN step with as many unit loads as flexstress-fea
has influence cases (one factorisation, one solve per load), displacements and stresses at every
node written for both (binary .frd of doubles, like flexstress's HDF5 doubles).

  ccx_deck.py deck MESH.inp N_MODES N_CASES OUT.inp   writes the deck
  ccx_deck.py compare JOB.dat MODES.h5                 prints the largest relative frequency difference
"""
import re
import sys

sys.path.insert(0, __file__.rsplit("/", 3)[0] + "/tests/solid")
from ccx_io import solid_mesh_lines  # noqa: E402


def deck(mesh_inp, n_modes, n_cases, out):
    text = open(mesh_inp).read()
    elset = re.search(r"\*ELEMENT, type=C3D10, ELSET=(\w+)", text).group(1)
    small = re.search(r"\*NSET,NSET=SMALL_BORE\n(.*?)\n\*", text, re.S).group(1)
    small_nodes = [int(x) for x in small.replace(",", " ").split()]
    # The unit loads: the three force components at the first nodes of the small-end bore.
    loads = [(small_nodes[k // 3], k % 3 + 1) for k in range(n_cases)]
    with open(out, "w") as f:
        f.write(solid_mesh_lines(mesh_inp))
        f.write("*MATERIAL,NAME=STEEL\n*ELASTIC\n210.e9,0.3\n*DENSITY\n7850.\n")
        f.write("*SOLID SECTION,ELSET=%s,MATERIAL=STEEL\n" % elset)
        f.write("*BOUNDARY\nBIG_BORE,1,3\n")
        f.write("*STEP\n*FREQUENCY\n%d\n*NODE FILE, DOUBLE\nU\n*EL FILE, DOUBLE\nS\n*END STEP\n" % n_modes)
        # OMEGA0 given: without it ccx takes the first load value as the shift (tests/solid/ccx_io.py).
        f.write("*STEP\n*GREEN\n*CLOAD,OMEGA0=0.\n")
        for node, dof in loads:
            f.write("%d,%d,1.\n" % (node, dof))
        f.write("*NODE FILE, DOUBLE\nU\n*EL FILE, DOUBLE\nS\n*END STEP\n")


def compare(dat, modes_h5):
    import h5py
    import numpy as np
    text = open(dat).read()
    block = text.split("E I G E N V A L U E   O U T P U T")[1].split("P A R T I C I P A T I O N")[0]
    rows = [l.split() for l in block.splitlines() if re.match(r"\s+\d+\s+[-+0-9.E]+\s", l)]
    f_ccx = np.array([float(r[3]) for r in rows])
    with h5py.File(modes_h5, "r") as h:
        f_ours = np.asarray(h["/omega_rad_s"]) / (2 * np.pi)
    n = min(len(f_ccx), len(f_ours))
    print("%.1e" % np.max(np.abs(f_ours[:n] / f_ccx[:n] - 1)))


if __name__ == "__main__":
    if sys.argv[1] == "deck":
        deck(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5])
    else:
        compare(sys.argv[2], sys.argv[3])
