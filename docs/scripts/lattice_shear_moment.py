#!/usr/bin/env python3
"""The wall shear that each viscous operator's pairs carry across a wall on a square
lattice, for the Wendland C2 kernel (docs/friction.md, "The viscous operator on the
lattice"), over the continuum's mu * gamma.

For u = gamma y the pairs across the wall carry, per unit length of wall,
  eq. (2)'s (monaghan): (d + 2) mu gamma sum_j V_j x_j^2 y_j^2 |W'(r_j)| / r_j^3
  Morris's:             mu gamma sum_j V_j y_j^2 |W'(r_j)| / r_j
with the sums over the lattice points j != 0 within the support 2h (dx = 1, V_j = 1).
"angle" turns the lattice by that many degrees against the wall.
Usage: python3 docs/scripts/lattice_shear_moment.py
"""
import math


def dW_dr(r, h):
    """W'(r) of the 2D Wendland C2 kernel, W = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1)."""
    q = r / h
    if q >= 2.0:
        return 0.0
    return 7.0 / (4.0 * math.pi * h * h) * (-5.0 * q * (1.0 - q / 2.0) ** 3) / h


def moments(h_over_dx, angle_deg=0.0):
    h = h_over_dx
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    n = int(2 * h) + 2
    monaghan = morris = 0.0
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            r = math.hypot(i, j)
            if r == 0.0 or r >= 2 * h:
                continue
            x, y = c * i + s * j, -s * i + c * j  # along and across the wall
            F = -dW_dr(r, h) / r
            monaghan += 4.0 * x * x * y * y * F / (r * r)
            morris += y * y * F
    return monaghan, morris


if __name__ == "__main__":
    print("h/dx  angle  monaghan  morris")
    for h_over_dx in (1.5, 2.0, 2.5, 3.0, 4.0):
        for angle in (0.0, 45.0):
            mo, mr = moments(h_over_dx, angle)
            print(f"{h_over_dx:4.1f}  {angle:5.1f}  {mo:.4f}    {mr:.5f}")
