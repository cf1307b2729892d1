#include "psph/io/snapshot_fields.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace psph {

namespace {

using When = SnapshotField::When;

// dA/dt from the rate of the kicked power s = A^e (EvolvedField): dA/dt = A^(1-e) ds/dt / e.
std::vector<double> entropy_rate(const Particles& p, std::size_t n, const SnapshotInfo& info) {
  const double e = info.kick_exponent;
  std::vector<double> rate(p.dthermal_dt.begin(), p.dthermal_dt.begin() + n);
  if (e != 1.0)
    for (std::size_t i = 0; i < n; ++i) rate[i] *= std::pow(p.entropy[i], 1.0 - e) / e;
  return rate;
}

// Descriptions are free text after the units in VarDescription: they must not contain the unit
// names U_M, U_L, U_T, U_V or "[K]", which pynbody would parse as units.
const std::array fields{
    SnapshotField{"Coordinates", "Coordinates", &Particles::pos, {0, 1, 0}, 0, "particle positions"},
    SnapshotField{"Velocities", "Velocities", &Particles::vel, {0, 1, -1}, 0, "particle velocities"},
    SnapshotField{"ParticleIDs", "ParticleIDs", &Particles::id, {0, 0, 0}, 0,
                  "unique particle identifiers"},
    SnapshotField{"Masses", "Masses", &Particles::mass, {1, 0, 0}, 0, "particle masses"},
    SnapshotField{"InternalEnergy", "InternalEnergies", &Particles::internal_energy, {0, 2, -2}, 0,
                  "specific internal energy u"},
    SnapshotField{"Density", "Densities", &Particles::density, {1, -3, 0}, 0,
                  "kernel mass density sum_j m_j W(r_ij, H_i)"},
    SnapshotField{"SmoothingLength", "SmoothingLengths", &Particles::h, {0, 1, 0}, 0,
                  "kernel support radius H: W(r, H) = 0 for r >= H"},
    SnapshotField{"Pressure", "Pressures", &Particles::pressure, {1, -1, -2}, 0, "pressure"},
    SnapshotField{"Entropy", "Entropies", &Particles::entropy, {1, -1, -2}, -1,
                  "entropic function A, P = A rho^gamma"},
    SnapshotField{"NumberOfNeighbours", "NumberOfNeighbours", &Particles::num_ngb, {0, 0, 0}, 0,
                  "effective neighbour number (4 pi / 3) H^3 ytilde / xtilde"},  // docs/equations.md
    SnapshotField{"Alpha", "ViscosityParameters", &Particles::alpha, {0, 0, 0}, 0,
                  "artificial-viscosity coefficient"},
    SnapshotField{"Acceleration", "Accelerations", &Particles::acc, {0, 1, -2}, 0, "acceleration",
                  When::acceleration},
    SnapshotField{"RateOfChangeOfEntropy", "RatesOfChangeOfEntropy", &entropy_rate,
                  {1, -1, -3}, -1, "dA/dt", When::entropy_rate},
    SnapshotField{"RateOfChangeOfInternalEnergy", "RatesOfChangeOfInternalEnergy",
                  &Particles::dthermal_dt, {0, 2, -3}, 0, "du/dt", When::energy_rate},
    SnapshotField{"Potential", "Potentials", &Particles::potential, {0, 2, -2}, 0,
                  "gravitational potential per unit mass, without the self-energy",
                  When::gravity},
    SnapshotField{"LongRangeAcceleration", "LongRangeAccelerations", &Particles::acc_pm,
                  {0, 1, -2}, 0, "TreePM mesh part of the acceleration, not in Acceleration",
                  When::long_range},
};

const std::array collisionless{
    CollisionlessField{"Coordinates", "Coordinates", &Collisionless::pos, {0, 1, 0}, 0,
                       "particle positions"},
    CollisionlessField{"Velocities", "Velocities", &Collisionless::vel, {0, 1, -1}, 0,
                       "particle velocities"},
    CollisionlessField{"ParticleIDs", "ParticleIDs", &Collisionless::id, {0, 0, 0}, 0,
                       "unique particle identifiers"},
    CollisionlessField{"Masses", "Masses", &Collisionless::mass, {1, 0, 0}, 0, "particle masses"},
    CollisionlessField{"Acceleration", "Accelerations", &Collisionless::acc, {0, 1, -2}, 0,
                       "gravitational acceleration", CollisionlessField::When::acceleration},
    CollisionlessField{"Potential", "Potentials", &Collisionless::potential, {0, 2, -2}, 0,
                       "gravitational potential per unit mass, without the self-energy",
                       CollisionlessField::When::gravity},
    CollisionlessField{"LongRangeAcceleration", "LongRangeAccelerations", &Collisionless::acc_pm,
                       {0, 1, -2}, 0, "TreePM mesh part of the acceleration, not in Acceleration",
                       CollisionlessField::When::long_range},
};

}  // namespace

template <class P>
bool SnapshotFieldOf<P>::wanted(const SnapshotInfo& info) const {
  const bool rate = info.write_thermal_rate;
  switch (when) {
    case When::always: return true;
    case When::acceleration: return info.write_acceleration;
    case When::entropy_rate: return rate && info.evolved == ThermalVariable::entropy;
    case When::energy_rate: return rate && info.evolved == ThermalVariable::energy;
    case When::gravity: return info.write_potential;
    case When::long_range: return info.write_long_range;
  }
  return false;
}

template struct SnapshotFieldOf<Particles>;
template struct SnapshotFieldOf<Collisionless>;

std::span<const SnapshotField> snapshot_fields() { return fields; }
std::span<const CollisionlessField> collisionless_fields() { return collisionless; }

}  // namespace psph
