// The pictures of one frame: trackers in their bands, and fields with fluid particles
// as squares of side dx coloured on a diverging map; tU/D in a corner.
#include "pictures.hpp"

#include "render/particle_pictures.hpp"

#include <cstdio>

namespace dsph::app {

void draw_pictures(const Case& c, const io::ParticleFrame& particles,
                   const io::OutlineFrame& bodies, std::size_t fluid,
                   const io::TrackerFrame* trackers, const std::filesystem::path& png_dir,
                   long index) {
  if (!c.render.enabled || c.render.fields.empty())
    return;
  std::filesystem::create_directories(png_dir);
  render::Frame frame;
  frame.lo = {c.domain.lo[0], c.domain.lo[1]};
  frame.hi = {c.domain.hi[0], c.domain.hi[1]};
  frame.width = c.render.width;
  frame.height = c.render.height;
  char label[64];
  std::snprintf(label, sizeof label, "tU/D = %.2f", particles.time * c.reference.U / c.reference.L);
  frame.label = label;
  for (const auto& outline : bodies.nodes)
    frame.bodies.push_back(render::Polygon{outline});
  const std::vector<double> x(particles.x.begin(), particles.x.begin() + fluid);
  const std::vector<double> y(particles.y.begin(), particles.y.begin() + fluid);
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
    const std::vector<double>& all = vorticity ? particles.vorticity : particles.pressure;
    std::vector<double> value(all.begin(), all.begin() + fluid);
    if (!vorticity) // pressure about its background, so the map's grey is p_b
      for (double& p : value)
        p -= c.fluid.p_background;
    render::render_field_png((png_dir / name).string(), frame, x, y, value,
                             vorticity ? "vorticity [1/s]" : "p - p_b [Pa]", c.resolution.dx);
  }
}

} // namespace dsph::app
