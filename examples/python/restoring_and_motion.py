#!/usr/bin/env python3
"""The shipped semi-submersible in its storm, in Python: the restoring curve of the positioning
system towards the weather, and the spectra of the vessel's WF and LF motion about the storm
equilibrium, plotted into PNGs.

    PYTHONPATH=build/release/python python3 examples/python/restoring_and_motion.py [OUT]

OUT (default out/) receives restoring.png and motion-spectra.png.
"""

import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import hawser

HERE = pathlib.Path(__file__).resolve().parent
CASE = HERE.parent / "semi-400m" / "case.toml"
KN = 1e3  # N per kN, for the plots' axes only: hawser works in SI
MODES = ("surge", "sway", "heave", "roll", "pitch", "yaw")


def plot_restoring(case, out):
    """Surge restoring force and the largest line tension against an offset towards the
    weather's going-to direction (south), intact and with the most loaded line broken."""
    offsets = np.arange(0.0, 40.5, 2.5)  # [m]
    south = math.pi  # global, from north clockwise [rad]
    fig, (force_ax, tension_ax) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, c in (("intact", case), ("line 12 broken", case.with_broken_lines([12]))):
        r = hawser.restoring(c, south, offsets)
        force_ax.plot(r.offsets, r.force[:, 0] / KN, marker="o", ms=3, label=label)
        tension_ax.plot(r.offsets, r.tensions.max(axis=1) / KN, marker="o", ms=3, label=label)
    force_ax.set(xlabel="offset towards 180 deg [m]", ylabel="surge restoring force [kN]",
                 title="Restoring force of the positioning system")
    tension_ax.set(xlabel="offset towards 180 deg [m]", ylabel="largest line tension [kN]",
                   title="Most loaded line")
    for ax in (force_ax, tension_ax):
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out / "restoring.png", dpi=110)
    plt.close(fig)


def plot_motion_spectra(case, out):
    """WF spectra of surge, sway and yaw and their LF spectra (wave drift and wind gusts)."""
    motion = hawser.motion(case)
    if not motion.converged:
        raise SystemExit(f"motion: {motion.message}")
    s = motion.spectra()
    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    for column, mode in enumerate(("surge", "sway", "yaw")):
        j = MODES.index(mode)
        unit = "rad" if j >= 3 else "m"
        wf = axes[0, column]
        wf.plot(s["wf_omega"], s["wf"][j])
        wf.set(title=f"WF {mode}: std {motion.wf_std[j]:.3g} {unit}", xlabel="omega [rad/s]",
               ylabel=f"S [{unit}^2 s/rad]")
        lf = axes[1, column]
        k = s["lf_dofs"].index(j)
        lf.plot(s["lf_omega"], s["lf_wave"][k], label="wave drift")
        lf.plot(s["lf_omega"], s["lf_wind"][k], label="wind gusts")
        lf.set(title=f"LF {mode}: std {motion.lf_std[j]:.3g} {unit}", xlabel="omega [rad/s]",
               ylabel=f"S [{unit}^2 s/rad]", xlim=(0, 0.15))
        lf.legend()
        for ax in (wf, lf):
            ax.grid(True, alpha=0.3)
    fig.suptitle(f"Motion spectra about the storm equilibrium ({case.environment})")
    fig.tight_layout()
    fig.savefig(out / "motion-spectra.png", dpi=110)
    plt.close(fig)
    return motion


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
    out.mkdir(parents=True, exist_ok=True)
    case = hawser.Case.load(CASE)
    plot_restoring(case, out)
    motion = plot_motion_spectra(case, out)
    print(f"python: restoring curve and motion spectra in {out}/ (surge WF std "
          f"{motion.wf_std[0]:.2f} m, LF std {motion.lf_std[0]:.2f} m)")


if __name__ == "__main__":
    main()
