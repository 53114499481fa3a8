// Whether the prescribed motions keep every body inside the tank and apart from the
// others until the run's end: checked before a run starts, so that a case whose body
// would reach a wall or another body is refused with the time it would happen.
#pragma once

#include "domain.hpp"
#include "solid.hpp"

#include <vector>

namespace dsph {

// Samples the bodies' rigid states at t = k dt, k = 0 .. steps, and throws InputError at
// the first sample at which a body's outline touches or crosses a wall of the tank (a
// side of a non-periodic axis), or another body's outline (a vertex of one inside the
// other). Along periodic axes the bodies are compared without wrapping.
void check_motion_clearance(const std::vector<Solid>& solids, const Domain& domain, double dt,
                            long steps);

} // namespace dsph
