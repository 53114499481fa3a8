# Sourced by the end-to-end scripts that compare run folders (restart.sh, ranks.sh):
# summary.json's figures and ledger.h5's dump, as text to compare. Needs fail() of
# common.sh.

# The figures of summary.json that a restart must reproduce, one "path value" a line:
# the particle counts, steps, time step, the ledger's residuals, the extension's and the
# trackers' counters and how many fluid particles got into a body. Wall times, speeds,
# the restart's own step and the checkpoint's path are left out. Every key must be there.
summary_figures() {
  awk -v file="$1" '
    BEGIN {
      n = split("case status particles.fluid particles.ghost steps dt_s end_time_s " \
                "final_relative_balance_residual max_relative_identity_residual " \
                "max_relative_eq17_residual ghost_extension.shepard_fallbacks " \
                "ghost_extension.mirror_nodes_without_fluid " \
                "particles_inside_bodies.largest_count " \
                "particles_inside_bodies.deepest_below_surface_dx " \
                "particles_inside_bodies.grazing_largest_count " \
                "particles_inside_bodies.grazing_samples " \
                "particles_inside_bodies.entry_largest_count " \
                "particles_inside_bodies.entry_samples " \
                "particles_inside_bodies.entry_episodes velocity_noise.rms_over_U " \
                "velocity_noise.particles trackers.count " \
                "trackers.projections wall_transport.law wall_transport.held_particle_stages " \
                "wall_transport.held_most_at_a_stage threads version", keys, " ")
      for (k = 1; k <= n; k++) wanted[keys[k]] = 1
    }
    /^  "[^"]*": \{$/ { split($0, q, "\""); parent = q[2] "."; next }
    /^  \}/ { parent = ""; next }
    /^ +"[^"]*": / {
      split($0, q, "\""); key = parent q[2]
      value = $0; sub(/^[^:]*: /, "", value); sub(/,$/, "", value)
      if (key in wanted) { print key, value; seen[key] = 1 }
    }
    END {
      for (k = 1; k <= n; k++)
        if (!(keys[k] in seen)) { print "MISSING " keys[k] " in " file; bad = 1 }
      exit bad
    }' "$1"
}

dump_ledger_h5() { # DIR OUT: the whole of DIR/ledger.h5 as text in OUT, less the first line (the file's name)
  h5dump "$1/ledger.h5" >"$2.raw" || fail "h5dump $1/ledger.h5 exited with $?"
  grep -q '^ *DATASET "t"' "$2.raw" || fail "the dump of $1/ledger.h5 has no dataset t"
  tail -n +2 "$2.raw" >"$2"
  test -s "$2" || fail "the dump of $1/ledger.h5 is empty"
}

