// The frames and pictures of a run: the particle, body and tracker frames (.vtu, .pvd)
// with the surface files every time.vtu_every, the PNG pictures every time.png_every, and
// both at the end.
#pragma once

#include "run_context.hpp"

namespace dsph::app {

class FrameWriter {
public:
  explicit FrameWriter(RunContext& run);
  // Writes what is due at the simulation's time (at the end: what was not written at
  // this time yet). Collective when cut: the frame, the pictures' rasters and the body
  // surfaces are each read where their fluid is; a cut run's particle frame is a .pvtu of
  // one piece a rank (its own fluid; the first's with every ghost), written by each.
  void write_if_due(bool end);

private:
  RunContext& run_;
  bool pictures_;
};

} // namespace dsph::app
