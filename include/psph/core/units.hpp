#pragma once
// GADGET-style internal units: the user picks length, mass and velocity; everything else follows.
namespace psph {

struct Units {
  double length_cm;
  double mass_g;
  double velocity_cm_per_s;

  double time_s() const { return length_cm / velocity_cm_per_s; }
  double density_cgs() const { return mass_g / (length_cm * length_cm * length_cm); }
  double energy_erg() const { return mass_g * velocity_cm_per_s * velocity_cm_per_s; }
  double specific_energy_cgs() const { return velocity_cm_per_s * velocity_cm_per_s; }
  double pressure_cgs() const { return energy_erg() / (length_cm * length_cm * length_cm); }
};

// GADGET's defaults: kpc, 1e10 Msun, km/s (the units yt's gadget_hdf5 frontend assumes).
Units default_units();

}  // namespace psph
