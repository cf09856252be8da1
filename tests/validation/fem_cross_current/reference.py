"""Independent reference for the finite-element line statics in a current
(tests/unit/line/test_fem_statics.cpp, "FemStatics.TheOutOfPlaneTopForceConvergesToTheContinuousLine"):
the continuous extensible cable in 3-D, integrated by scipy's collocation solver (solve_bvp),
not by bars.

The line: one segment, unstretched length L = 500 m, submerged weight w = 800 N/m, EA = 6e8 N,
diameter 0.1 m, CDN = 1.2, CDL = 0.3, no seabed; the anchor at the origin, the fairlead at
(400, 0, 250) m (x towards the fairlead, y to its left, z up); a uniform current of 1.5 m/s across
the vertical plane (+y); rho = 1025 kg/m^3.

Shooting: the force at the anchor F(0) is found (scipy.optimize.least_squares) so that the integral
(scipy.integrate.solve_ivp, DOP853, rtol 1e-12) of the equations below from the anchor reaches
the fairlead. Unknowns along the unstretched arc length s: the position r and the internal force F = T t
(t the unit tangent, pointing towards the fairlead):
    dr/ds = t (1 + T/EA),
    dF/ds = (0, 0, w) - (1 + T/EA) * 1/2 rho D (CDN |U_n| U_n + CDL |U_t| U_t),
U_t = (U . t) t, U_n = U - U_t (the drag per stretched metre, as the bars of the model,
decisions D-101). Boundary conditions r(0) = 0, r(L) = fairlead. The force of the line on the
vessel is -F(L).

Run:  /usr/bin/python3 tests/validation/fem_cross_current/reference.py
It prints the reference numbers the test holds (reference.txt, committed beside it).
"""

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import least_squares

L = 500.0
W = 800.0
EA = 6.0e8
D = 0.1
CDN = 1.2
CDL = 0.3
RHO = 1025.0
U = np.array([0.0, 1.5, 0.0])
FAIRLEAD = np.array([400.0, 0.0, 250.0])


def rhs(s, y):
    F = y[3:6]
    T = np.linalg.norm(F, axis=0)
    t = F / T
    stretch = 1.0 + T / EA
    Ut = (U @ t) * t
    Un = U - Ut
    drag = 0.5 * RHO * D * (CDN * np.linalg.norm(Un) * Un + CDL * np.linalg.norm(Ut) * Ut)
    dr = t * stretch
    dF = np.array([0.0, 0.0, W]) - stretch * drag
    return np.concatenate([dr, dF])


def shoot(F0):
    y0 = np.concatenate([np.zeros(3), F0])
    return solve_ivp(rhs, (0.0, L), y0, method="DOP853", rtol=1e-12, atol=1e-9,
                     dense_output=True)


def miss(F0_scaled):
    sol = shoot(F0_scaled * 1e5)
    return sol.y[0:3, -1] - FAIRLEAD


def start():
    """The scaled anchor force of the line in still water, found from a sweep of H (V0 = 0)."""
    best = None
    for H in np.linspace(1.0, 20.0, 39):
        for V in np.linspace(-4.0, 4.0, 17):
            sol = shoot(np.array([H, 0.0, V]) * 1e5)
            err = np.linalg.norm(sol.y[0:3, -1] - FAIRLEAD)
            if best is None or err < best[0]:
                best = (err, np.array([H, 0.0, V]))
    return best[1]


def main():
    fit = least_squares(miss, start(), xtol=1e-15, ftol=1e-15, gtol=1e-15)
    assert fit.success, fit.message
    F0 = fit.x
    sol = shoot(F0 * 1e5)
    top = -sol.y[3:6, -1]
    anchor = sol.y[3:6, 0]
    print(f"closure error at the fairlead [m]: {np.linalg.norm(sol.y[0:3, -1] - FAIRLEAD):.3e}")
    print(f"fairlead force on the vessel [N]: {top[0]:.6f} {top[1]:.6f} {top[2]:.6f}")
    print(f"fairlead tension [N]: {np.linalg.norm(top):.6f}")
    print(f"force on the anchor [N]: {anchor[0]:.6f} {anchor[1]:.6f} {anchor[2]:.6f}")
    mid = sol.sol(0.5 * L)[0:3]
    print(f"mid-length position [m]: {mid[0]:.6f} {mid[1]:.6f} {mid[2]:.6f}")


if __name__ == "__main__":
    main()
