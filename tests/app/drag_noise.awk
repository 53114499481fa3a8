# The pressure drag's noise of issue 15: over samples with t in [t0, t1], the standard
# deviation of Cd_p about its moving mean over `width` (the samples within width/2 of
# each), over the mean of Cd_p. Reads forces.csv (t first, then BODY:Cd_p among the
# columns); prints the noise as a fraction.
# Usage: awk -F, -v body=NAME -v t0=2 -v t1=5 -v width=0.5 -f drag_noise.awk forces.csv
NR == 1 {
  for (k = 1; k <= NF; k++)
    if ($k == body ":Cd_p")
      column = k
  if (!column) {
    print "no column " body ":Cd_p" > "/dev/stderr"
    exit 1
  }
  next
}
{
  n++
  t[n] = $1
  cd[n] = $column
}
END {
  if (!column)
    exit 1
  for (i = 1; i <= n; i++) {
    if (t[i] < t0 || t[i] > t1)
      continue
    sum = 0
    count = 0
    for (j = 1; j <= n; j++)
      if (t[j] >= t[i] - width / 2 && t[j] <= t[i] + width / 2) {
        sum += cd[j]
        count++
      }
    d = cd[i] - sum / count
    squares += d * d
    total += cd[i]
    samples++
  }
  printf "%.4f\n", sqrt(squares / samples) / (total / samples)
}
