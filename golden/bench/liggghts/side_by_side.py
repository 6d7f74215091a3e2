#!/usr/bin/python3
"""triax-bench against LIGGGHTS 3.8 on the very same spheres, one core each.

    side_by_side.py SPHERES.csv BOX STEPS [--triax-bench PATH] [--liggghts PATH] [--repeats N]

SPHERES.csv is what `triax-bench --export-csv` writes (x,y,z,r,fraction; SI),
BOX its wall box "xmin,xmax,ymin,ymax,zmin,zmax" (m). Both codes step the
packing at rest for STEPS steps with the same linear law: normal and
tangential springs kn = ks = k_i k_j / (k_i + k_j), k_i = 400 MPa x r_i
(ball-wall in series with 1e7 N/m), Coulomb friction 0.5 between spheres,
smooth walls, no dashpot, and the same time step 0.2 sqrt(m_min / k_max).
Differences that stay: triax damps locally (alpha 0.7) and servo-holds its
walls, LIGGGHTS has fixed walls and no damping (neither affects the cost of
a step much); LIGGGHTS needs one atom type per radius, so the spheres must
come in a few sizes (size_spread 0, as the study's).

Prints one line per code with particle-steps/s (the best of --repeats) and
their ratio. Needs only the Python standard library.
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

K0 = 400e6          # N/m per m
WALL_K = 1e7        # N/m
DENSITY = 2530.0    # kg/m^3
FRICTION = 0.5
SAFETY = 0.2


def series(a, b):
    return a * b / (a + b)


def read_spheres(path):
    spheres = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        if header[:4] != ["x", "y", "z", "r"]:
            sys.exit(f"{path}: expected a header x,y,z,r[,fraction], got {','.join(header)}")
        for line in f:
            if line.strip():
                x, y, z, r = (float(v) for v in line.split(",")[:4])
                spheres.append((x, y, z, r))
    return spheres


def liggghts_inputs(spheres, box, steps, folder):
    radii = sorted({round(r, 15) for (_, _, _, r) in spheres})
    if len(radii) > 8:
        sys.exit(f"{len(radii)} distinct radii: LIGGGHTS needs a type per radius; use a packing of few sizes")
    type_of = {r: k + 1 for k, r in enumerate(radii)}
    wall_type = len(radii) + 1
    n_types = wall_type
    k = [K0 * r for r in radii]

    def pair_table(value):
        rows = []
        for i in range(n_types):
            for j in range(n_types):
                rows.append(value(i, j))
        return " ".join(f"{v:.17g}" for v in rows)

    def kn(i, j):
        if i == wall_type - 1 and j == wall_type - 1:
            return WALL_K
        if i == wall_type - 1 or j == wall_type - 1:
            return series(k[j if i == wall_type - 1 else i], WALL_K)
        return series(k[i], k[j])

    def mu(i, j):
        return 0.0 if wall_type - 1 in (i, j) else FRICTION

    r_min, r_max = radii[0], radii[-1]
    m_min = DENSITY * 4.0 / 3.0 * math.pi * r_min ** 3
    k_max = max(series(K0 * r_min, K0 * r_max), series(K0 * r_min, WALL_K))
    dt = SAFETY * math.sqrt(m_min / k_max)

    data = os.path.join(folder, "spheres.data")
    with open(data, "w") as f:
        f.write("spheres from triax-bench --export-csv\n\n")
        f.write(f"{len(spheres)} atoms\n{n_types} atom types\n\n")
        f.write(f"{box[0]:.17g} {box[1]:.17g} xlo xhi\n{box[2]:.17g} {box[3]:.17g} ylo yhi\n"
                f"{box[4]:.17g} {box[5]:.17g} zlo zhi\n\nAtoms\n\n")
        for n, (x, y, z, r) in enumerate(spheres, start=1):
            f.write(f"{n} {type_of[round(r, 15)]} {2 * r:.17g} {DENSITY} {x:.17g} {y:.17g} {z:.17g}\n")

    deck = os.path.join(folder, "in.bench")
    zeros = pair_table(lambda i, j: 0.0)
    walls = "\n".join(
        f"fix wall{n} all wall/gran model hooke/stiffness tangential history primitive type {wall_type} {axis}plane {box[n]:.17g}"
        for n, axis in enumerate(["x", "x", "y", "y", "z", "z"]))
    with open(deck, "w") as f:
        f.write(f"""atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data {data}
neighbor {0.2 * r_min:.17g} bin
neigh_modify delay 0
fix kn all property/global kn peratomtypepair {n_types} {pair_table(kn)}
fix kt all property/global kt peratomtypepair {n_types} {pair_table(kn)}
fix gn all property/global gamman peratomtypepair {n_types} {zeros}
fix gt all property/global gammat peratomtypepair {n_types} {zeros}
fix mu all property/global coefficientFriction peratomtypepair {n_types} {pair_table(mu)}
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {dt:.17g}
{walls}
fix integrate all nve/sphere
thermo_style custom step atoms ke
thermo {max(steps, 1)}
run 0
run {steps}
""")
    return deck


def time_liggghts(binary, deck, folder):
    out = subprocess.run([binary, "-in", deck, "-log", os.path.join(folder, "log.liggghts")], cwd=folder,
                         capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    if out.returncode != 0:
        sys.exit(f"liggghts failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs? for (\d+) steps with (\d+) atoms", out.stdout)
    seconds, steps, atoms = loops[-1]
    return int(steps) * int(atoms) / float(seconds)


def time_triax(binary, csv, box, steps):
    out = subprocess.run([binary, "--import-csv", csv, "--box", ",".join(f"{v:.17g}" for v in box),
                          "--steps", str(steps), "--threads", "1"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"triax-bench failed:\n{out.stderr[-2000:]}")
    return float(re.search(r"^particle_steps_per_second: ([0-9.eE+-]+)", out.stdout, re.M).group(1))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv")
    p.add_argument("box", help="xmin,xmax,ymin,ymax,zmin,zmax in m")
    p.add_argument("steps", type=int)
    p.add_argument("--triax-bench", default="triax-bench")
    p.add_argument("--liggghts", default="liggghts")
    p.add_argument("--repeats", type=int, default=3)
    a = p.parse_args()
    box = [float(v) for v in a.box.split(",")]
    if len(box) != 6:
        sys.exit("box: expected xmin,xmax,ymin,ymax,zmin,zmax")
    spheres = read_spheres(a.csv)
    with tempfile.TemporaryDirectory() as folder:
        deck = liggghts_inputs(spheres, box, a.steps, folder)
        triax = liggghts = 0.0
        for _ in range(a.repeats):  # interleaved, best of N: the machine drifts
            triax = max(triax, time_triax(a.triax_bench, a.csv, box, a.steps))
            liggghts = max(liggghts, time_liggghts(a.liggghts, deck, folder))
    print(f"spheres: {len(spheres)}  steps: {a.steps}")
    print(f"triax-bench particle_steps_per_second: {triax:.4g}")
    print(f"liggghts    particle_steps_per_second: {liggghts:.4g}")
    print(f"ratio: {triax / liggghts:.2f}")


if __name__ == "__main__":
    main()
