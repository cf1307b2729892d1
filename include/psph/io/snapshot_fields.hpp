#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/io/snapshot_info.hpp"
#include "psph/io/unit_dims.hpp"

namespace psph {

// One dataset of a PartType group of a snapshot, a field of P (Particles for PartType0,
// Collisionless for PartType1-5), under its name in each layout (GADGET's singular names,
// SWIFT's plural ones: pynbody's SwiftSnap maps only the plural names). Adding a field to
// snapshots is one line in the table returned by snapshot_fields() or collisionless_fields().
template <class P>
struct SnapshotFieldOf {
  using Ids = std::vector<std::uint64_t> P::*;
  using Scalars = std::vector<double> P::*;
  using Vectors = Vec3Field P::*;  // written as (N, 3)
  // A column computed from the first n particles (a quantity P holds in another form).
  using Derived = std::vector<double> (*)(const P&, std::size_t n, const SnapshotInfo&);
  enum class When { always, acceleration, entropy_rate, energy_rate, gravity, long_range };

  const char* gadget_name;
  const char* swift_name;
  std::variant<Ids, Scalars, Vectors, Derived> member;
  UnitDims dims;       // in M, L, t ...
  double gamma_power;  // ... times (M L^-3)^(gamma_power * gamma): -1 for A = P / rho^gamma
  const char* description;
  When when = When::always;

  const char* name_in(SnapshotFormat format) const {
    return format == SnapshotFormat::swift ? swift_name : gadget_name;
  }
  UnitDims dims_for(double gamma) const {
    // A = P / rho^gamma (Hopkins 2012, sec. 2: P_i = A_i (m_i / Delta V_i)^gamma); rho is M L^-3.
    const double p = gamma_power * gamma;
    return UnitDims{dims.mass + p, dims.length - 3.0 * p, dims.time};
  }
  bool wanted(const SnapshotInfo& info) const;
};

using SnapshotField = SnapshotFieldOf<Particles>;
using CollisionlessField = SnapshotFieldOf<Collisionless>;

std::span<const SnapshotField> snapshot_fields();
// Coordinates, Velocities, ParticleIDs, Masses, Acceleration (OutputAccelerations 1; with TreePM
// also LongRangeAcceleration) and Potential (SelfGravity 1), with the units and names of the
// gas's datasets.
std::span<const CollisionlessField> collisionless_fields();

}  // namespace psph
