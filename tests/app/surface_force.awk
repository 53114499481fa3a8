# The force coefficients of one surface/<body>_NNNNNN.csv, integrated round the outline
# by the midpoint rule on its segments (the rows run counter-clockwise, closing by
# themselves): Cd_p = -(1/L) sum Cp n.e ds, Cd_v = (1/L) sum Cf t.e ds along e = ex, and
# the lift parts along ey, with n ds = (dy, -dx) outward and t ds = (dx, dy) counter-
# clockwise (README, "Surface distributions"). Prints "Cd_p Cl_p Cd_v Cl_v area", area
# the outline's signed area (> 0 when counter-clockwise). Usage: awk -F, -v L=1 -f THIS F.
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
    Cd_p -= p * dy; Cl_p += p * dx
    Cd_v += f * dx; Cl_v += f * dy
    area += 0.5 * (x[i] * y[j] - x[j] * y[i])
  }
  printf "%.10g %.10g %.10g %.10g %.10g\n", Cd_p / L, Cl_p / L, Cd_v / L, Cl_v / L, area
}
