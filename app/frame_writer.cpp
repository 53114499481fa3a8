// The frames and pictures of a run, on their intervals.
#include "frame_writer.hpp"

#include "decomposition/mpi_session.hpp"
#include "io/particle_output.hpp"
#include "ledger_plots.hpp"
#include "output_frames.hpp"
#include "pictures.hpp"
#include "render/particle_pictures.hpp"
#include "stepper/phase_clock.hpp"
#include "surface_output.hpp"

#include <optional>

namespace dsph::app {

FrameWriter::FrameWriter(RunContext& run)
    : run_(run), pictures_(run.c().render.enabled && !run.c().render.fields.empty()) {}

void FrameWriter::write_if_due(bool end) {
  const Case& c = run_.c();
  Simulation& sim = run_.sim();
  RunRecord& record = run_.record;
  const double t = sim.time();
  auto due = [&](const Interval& i, bool wanted) {
    return wanted && (end ? i.due_at_end(t) : i.due(t));
  };
  const bool vtu = due(record.vtu, c.time.vtu_every > 0.0);
  const bool png = due(record.png, pictures_ && c.time.png_every > 0.0);
  if (!vtu && !png)
    return;
  PhaseClock clock;
  const io::ParticleFrame part = run_.run.frame_part();
  if (vtu && run_.run.cut())
    io::write_vtu(part, io::VtkSeries::piece_path(run_.out, "particles", record.particle_frames,
                                                  decomposition::world_rank())
                            .string());
  io::OutlineFrame outlines = outline_frame(sim);
  std::optional<FieldRasters> rasters;
  if (png && draws_fields(c))
    rasters = field_rasters(sim, render::field_raster_size(picture_frame(c, t, outlines)));
  const std::vector<SurfaceTable> surfaces = surface_tables(sim);
  if (vtu) {
    run_.run.wait_for_ranks(); // every piece on disk before the .pvtu lists it
    ++record.particle_frames;
  }
  if (run_.writer()) {
    RunFiles& files = *run_.files;
    io::RunSummary& summary = run_.summary;
    add_surface_distributions(surfaces, outlines);
    const io::TrackerFrame tracker_points = tracker_frame(sim);
    if (vtu) {
      if (run_.run.cut())
        files.particles.write_pieces(part.time, decomposition::world_size());
      else
        files.particles.write(part);
      if (files.body) {
        write_surface_csv(surfaces, run_.out, files.body->frames());
        files.body->write(outlines);
        record.body_frames = files.body->frames();
      }
      if (files.tracker) {
        files.tracker->write(tracker_points);
        record.tracker_frames = files.tracker->frames();
      }
      summary.output_times.frames_s += clock.lap();
    }
    if (png) {
      draw_pictures(c, t, outlines, rasters ? &*rasters : nullptr, &tracker_points,
                    run_.out / "png", record.pictures);
      if (!surfaces.empty())
        draw_surface_plot(c, surfaces, run_.out / "png", record.pictures);
      summary.output_times.pictures_s += clock.lap();
    }
  }
  if (vtu)
    record.vtu.done(t);
  if (png) {
    ++record.pictures;
    record.png.done(t);
  }
}

} // namespace dsph::app
