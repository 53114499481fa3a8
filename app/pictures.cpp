// The pictures of one frame: trackers in their bands, and fields interpolated to the
// pixels (field_raster.hpp) coloured on a diverging map; tU/D in a corner.
#include "pictures.hpp"

#include "render/particle_pictures.hpp"

#include <cstdio>
#include <optional>

namespace dsph::app {

render::Frame picture_frame(const Case& c, double time, const io::OutlineFrame& bodies) {
  render::Frame frame;
  frame.lo = {c.domain.lo[0], c.domain.lo[1]};
  frame.hi = {c.domain.hi[0], c.domain.hi[1]};
  frame.width = c.render.width;
  frame.height = c.render.height;
  char label[64];
  std::snprintf(label, sizeof label, "tU/D = %.2f", time * c.reference.U / c.reference.L);
  frame.label = label;
  for (const auto& outline : bodies.nodes)
    frame.bodies.push_back(render::Polygon{outline});
  return frame;
}

render::Frame picture_frame(const Case& c, const io::ParticleFrame& particles,
                            const io::OutlineFrame& bodies) {
  return picture_frame(c, particles.time, bodies);
}

bool draws_fields(const Case& c) {
  if (!c.render.enabled)
    return false;
  for (const std::string& field : c.render.fields)
    if (field != "trackers")
      return true;
  return false;
}

void draw_pictures(const Case& c, double time, const io::OutlineFrame& bodies,
                   const FieldRasters* rasters, const io::TrackerFrame* trackers,
                   const std::filesystem::path& png_dir, long index) {
  if (!c.render.enabled || c.render.fields.empty())
    return;
  std::filesystem::create_directories(png_dir);
  const render::Frame frame = picture_frame(c, time, bodies);
  for (const std::string& field : c.render.fields) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%06ld.png", field.c_str(), index);
    if (field == "trackers") {
      if (trackers != nullptr && !trackers->x.empty())
        render::render_trackers_png((png_dir / name).string(), frame, trackers->x, trackers->y,
                                    trackers->band, c.trackers.spacing);
      continue;
    }
    const bool vorticity = field == "vorticity";
    render::render_raster_png((png_dir / name).string(), frame,
                              vorticity ? rasters->vorticity : rasters->pressure,
                              vorticity ? "vorticity [1/s]" : "p - p_b [Pa]");
  }
}

void draw_pictures(const Case& c, const io::ParticleFrame& particles,
                   const io::OutlineFrame& bodies, std::size_t fluid,
                   const io::TrackerFrame* trackers, const std::filesystem::path& png_dir,
                   long index) {
  std::optional<FieldRasters> rasters; // made once for both fields, when one is drawn
  if (draws_fields(c))
    rasters = field_rasters(c, particles, fluid,
                            render::field_raster_size(picture_frame(c, particles, bodies)));
  draw_pictures(c, particles.time, bodies, rasters ? &*rasters : nullptr, trackers, png_dir, index);
}

} // namespace dsph::app
