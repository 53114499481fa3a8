# The fluid's force on a body from one surface/<body>_NNNNNN.csv, integrated round the
# outline by the midpoint rule on its segments (the rows run counter-clockwise, closing by
# themselves), as coefficients F/(q L) along x and y: the pressure part -(1/L) sum Cp n ds
# and the friction part (1/L) sum Cf t ds, with n ds = (dy, -dx) outward and t ds = (dx,
# dy) counter-clockwise (README, "Outputs"). Prints "cx_p cy_p cx_v cy_v area", area the
# outline's signed area (> 0 when counter-clockwise). A body moving along +x has the drag
# Cd = -cx and, at rest, the lift Cl = cy. Usage: awk -F, -v L=1 -f THIS FILE.
NR == 1 {
  for (k = 1; k <= NF; k++) col[$k] = k
  next
}
{
  n++
  x[n] = $col["x"]; y[n] = $col["y"]; cp[n] = $col["Cp"]; cf[n] = $col["Cf"]
}
END {
  for (i = 1; i <= n; i++) {
    j = i % n + 1
    dx = x[j] - x[i]; dy = y[j] - y[i]
    p = 0.5 * (cp[i] + cp[j]); f = 0.5 * (cf[i] + cf[j])
    cx_p -= p * dy; cy_p += p * dx
    cx_v += f * dx; cy_v += f * dy
    area += 0.5 * (x[i] * y[j] - x[j] * y[i])
  }
  printf "%.10g %.10g %.10g %.10g %.10g\n", cx_p / L, cy_p / L, cx_v / L, cy_v / L, area
}
