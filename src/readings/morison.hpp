// Morison's equation for a body oscillating in line in fluid at rest (Morison et al. 1950,
// in the form Dütsch et al. 1998 fitted to the in-line oscillating cylinder): the fluid's
// force along the motion's direction e,
//   F(t) = -(1/2) rho0 L Cd |u| u - Ci rho0 A du/dt,
// u and du/dt the body's velocity and acceleration along e, L its reference length, A its
// area. Written in the coefficient of forces.csv, Cd(t) = -F / ((1/2) rho0 U^2 L),
//   Cd(t) = Cd_M |u| u / U^2 + Ci 2 A (du/dt) / (U^2 L),
// whose two coefficients are fitted by least squares over the window's samples (the
// normal equations of two unknowns). For a harmonic u over whole periods this is
// Morison's own fit: |u| u and du/dt are orthogonal there, so each coefficient is its
// Fourier average. Ci is the inertia of the fluid moved with the body over rho0 A: 1 for a
// circle in potential flow (its added mass), more in a viscous fluid (the Stokes layer)
// or a tank (the blockage).
#pragma once

#include <vector>

namespace dsph {

struct MorisonFit {
  double Cd = 0;     // drag coefficient of |u| u
  double Ci = 0;     // inertia coefficient of du/dt
  double misfit = 0; // rms of the fit's residual over that of Cd(t) about its mean
  long samples = 0;
};

// From the samples Cd(t_k) (Cd_p + Cd_v), u(t_k) and du/dt(t_k) along e; U [m/s] and L [m]
// the reference speed and length of Cd, A [m^2] the body's area. Throws
// std::invalid_argument for mismatched lengths, fewer than 4 samples, or a motion whose
// |u| u and du/dt cannot be told apart (at rest, or a constant acceleration).
MorisonFit morison_fit(const std::vector<double>& Cd, const std::vector<double>& u,
                       const std::vector<double>& dudt, double U, double L, double A);

} // namespace dsph
