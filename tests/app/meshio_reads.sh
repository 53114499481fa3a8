#!/usr/bin/env bash
# The .vtu frames read by a reader other than VTK's own: meshio (Debian's python3-meshio,
# pure Python, zlib and LZMA only), which must open the default compression. Every fluid
# particle of a uniform stream (0.3, -0.2) m/s at p_b = 0.5 Pa reads that velocity and
# pressure in every frame (to 1e-9), and the tracker frame of a square held still in fluid
# at rest holds the 500 trackers of its 50 x 10 lattice less the 100 the body covers, at
# rest. With output.vtu_compression = "lz4" meshio refuses the frame: the test can tell.
# (The outline frames, body/*.vtu, carry the bodies' names as a string field array, which
# meshio 7.0 does not parse whatever the compression.)
# Usage: meshio_reads.sh DELTASPH DATA_DIR WORK_DIR
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
data=$case
python=/usr/bin/python3
"$python" -c 'import meshio' 2>/dev/null || fail "no meshio for $python (Debian's python3-meshio; setup.sh installs it)"
"$app" run "$data/uniform_stream.toml" --threads 1 --set time.vtu_every=0.1 --out "$work/stream" \
  >/dev/null 2>"$work/stream.log" || fail "uniform stream: $(tail -n 3 "$work/stream.log")"
"$app" run "$data/square_gravity.toml" --threads 1 --set body[0].motion.law=fixed --set time.end=0.2 \
  --set time.vtu_every=0.1 --set render.enabled=false --out "$work/square" >/dev/null 2>"$work/square.log" ||
  fail "square: $(tail -n 3 "$work/square.log")"
"$python" - "$work" <<'PY' || fail "meshio does not read the frames as physics fixes them"
import glob, sys
import meshio
import numpy as np
work = sys.argv[1]
frames = sorted(glob.glob(work + "/stream/particles/*.vtu"))
assert len(frames) == 3, frames
for f in frames:
    m = meshio.read(f)
    fluid = m.point_data["type"] == 0
    assert fluid.sum() == 400, (f, fluid.sum())
    u = m.point_data["velocity"][fluid]
    assert np.abs(u[:, 0] - 0.3).max() < 1e-9 and np.abs(u[:, 1] + 0.2).max() < 1e-9, f
    assert np.abs(m.point_data["pressure"][fluid] - 0.5).max() < 1e-9, f
m = meshio.read(work + "/square/trackers/trackers_000000.vtu")
assert len(m.points) == 400, len(m.points)
assert np.abs(m.point_data["velocity"]).max() == 0.0
print("meshio read %d particle frames and a tracker frame as physics fixes them" % len(frames))
PY
# With lz4 meshio cannot: the check above reads the compression it is given.
"$app" run "$data/uniform_stream.toml" --threads 1 --set time.vtu_every=0.1 \
  --set 'output.vtu_compression="lz4"' --out "$work/lz4" >/dev/null 2>"$work/lz4.log" ||
  fail "lz4: $(tail -n 3 "$work/lz4.log")"
if "$python" -c 'import meshio, sys; meshio.read(sys.argv[1])' "$work/lz4/particles/particles_000001.vtu" 2>/dev/null; then
  fail "meshio read an lz4 frame: the test would not tell the compressions apart"
fi
echo "an lz4 frame is refused by meshio, as expected"
