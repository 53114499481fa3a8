// The ledger's plots at the end of a run (the paper's Fig. 3-5, 8, 10-11) and the
// convergence study's (Fig. 6-7), drawn with render/'s charts against tU/D.
#pragma once

#include "base/case.hpp"
#include "ledger_history.hpp"
#include "surface_output.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dsph::app {

// png/powers.png: dEM_dt, dEC_dt, P_V, P_delta, Ps_P, Ps_C, Pbf_P, Ps_V, Pbf_V;
// png/energy.png: E_M - E_M(0), E_C - E_C(0), Q_V, W_bf, W_s. Nothing if rendering is
// off or there are fewer than two rows.
void draw_ledger_plots(const Case& c, const LedgerHistory& ledger,
                       const std::filesystem::path& png_dir);

// png/forces.png: per body Cd_p, Cd_v, Cd and Cl (forces.csv's columns) against tU/D.
// Nothing if rendering is off, there are fewer than two rows or no body.
void draw_force_plot(const Case& c, const LedgerHistory& forces,
                     const std::filesystem::path& png_dir);

// png/probes.png: u, v and p - p_b of each point probe against tU/D (line probes are in
// probes.csv). Nothing if rendering is off or no point probe has two samples.
void draw_probe_plot(const Case& c, const LedgerHistory& probes,
                     const std::filesystem::path& png_dir);

// For each named free body (bodies.csv's and ledger.csv's columns "<body>:..."):
// png/<body>_path.png, its reference point's path (y against x, in L);
// png/<body>_motion.png, its displacement from the start in L and its velocity in U
// against tU/L; png/<body>_energy.png, its ledger (E_K, E_P, E_S less their start,
// W_fluid, Q_D, W_A, W_drive) against tU/L. Nothing if rendering is off or there are
// fewer than two rows.
void draw_free_body_plots(const Case& c, const LedgerHistory& bodies, const LedgerHistory& ledger,
                          const std::vector<std::string>& names,
                          const std::filesystem::path& png_dir);

// png/surface_NNNNNN.png (NNNNNN = index): Cp and 10 Cf of each body against the angle from
// its front stagnation point. Nothing if rendering is off.
void draw_surface_plot(const Case& c, const std::vector<SurfaceTable>& tables,
                       const std::filesystem::path& png_dir, long index);

// One run of a convergence study: its D/dx and its ledger.
struct ResolvedRun {
  double D_over_dx = 0.0;
  LedgerHistory ledger;
};
// convergence.png: dP_V, dP_P and dP_C against tU/D for each resolution.
void draw_convergence_plot(const Case& c, const std::vector<ResolvedRun>& runs,
                           const std::filesystem::path& path);

} // namespace dsph::app
