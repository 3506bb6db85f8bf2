#!/usr/bin/python3
"""Plots the highway-bridge example (README.md): the unit influence lines of the midspan
moment and the pier reaction, and the midspan moment of the crossing against the truck's
position beside its static influence line (their ratio at the peak is the DAF).

    plot.py OUT [PNG]

OUT is the --out folder of `trestle influence` and of `trestle run ... --out OUT/run`.
Needs matplotlib (Debian: python3-matplotlib), as docs/validation/make_seed_lab_report.py.
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    return {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(head)}


def main():
    out = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else "highway-bridge.png"
    unit = columns(f"{out}/influence_unit.csv")
    truck = columns(f"{out}/influence_truck.csv")
    girder = columns(f"{out}/run/girder.csv")
    vehicle = columns(f"{out}/run/vehicle_truck.csv")
    moment, reaction = "girder:deck.L2.30_My2_N*m", "pier:deck.2.21_reaction_uz_N"

    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 7.5))
    a.plot(unit["position_m"], [-m for m in unit[moment]], label="sagging moment at midspan of span 2 (m)")
    a.plot(unit["position_m"], unit[reaction], label="reaction of the pier at x = 30 m (N/N)")
    for x in (30, 70):
        a.axvline(x, color="grey", lw=0.8, ls=":")
    a.axhline(0, color="black", lw=0.6)
    a.set_xlabel("unit load position along the lane (m)")
    a.set_title("Influence lines of girder 2 (1 N moving along the truck's lane)")
    a.legend(fontsize=8)

    b.plot(truck["position_m"], [-m / 1e3 for m in truck[moment]], label="static: the truck's axle loads (influence line)")
    b.plot(vehicle["cg_x_m"], [-m / 1e3 for m in girder["deck.L2.30_My2_N*m"]], lw=0.8,
           label="dynamic: crossing at 25 m/s, class B road")
    b.axhline(0, color="black", lw=0.6)
    b.set_xlim(-5, 115)
    b.set_xlabel("truck's centre of mass, x (m)")
    b.set_ylabel("sagging moment (kN m)")
    b.set_title("Midspan moment of girder 2 under the 40 t five-axle truck")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
