// A case as a run reads it; the background pressure of a case that names none, from its
// bodies and their motions.
#include "flow_defaults.hpp"

#include "fluid/background_pressure.hpp"
#include "geometry/scene.hpp"
#include "stepper/time_step.hpp"

namespace dsph::app {

void resolve_flow_defaults(io::LoadedCase& loaded) {
  if (loaded.background_pressure_given)
    return;
  const Case& c = loaded.data;
  std::vector<Solid> bodies;
  for (std::size_t k = 0; k < c.bodies.size(); ++k) {
    const BodyShape& shape = c.bodies[k].shape;
    Solid s;
    s.name = shape.name; // the loader names unnamed bodies; for the reason's text only
    s.reference_point = shape.center;
    s.motion = c.bodies[k].motion;
    for (const Vec& v : geometry::load_outline(shape))
      s.outline.push_back(v - shape.center);
    bodies.push_back(std::move(s));
  }
  const TimeStep ts = choose_time_step(c);
  const BackgroundPressure p = default_background_pressure(c, bodies, ts.dt, ts.steps);
  io::set_default_background_pressure(loaded, p.value, p.why);
}

io::LoadedCase load_run_case(const std::filesystem::path& path,
                             const std::vector<std::string>& overrides,
                             std::optional<double> D_over_dx) {
  io::LoadedCase loaded = io::load_case(path, overrides, D_over_dx);
  resolve_flow_defaults(loaded);
  return loaded;
}

} // namespace dsph::app
