#pragma once
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/io/snapshot_info.hpp"
#include "psph/io/unit_dims.hpp"

namespace psph {

// One PartType0 dataset of a snapshot, under its name in each layout (GADGET's singular names,
// SWIFT's plural ones: pynbody's SwiftSnap maps only the plural names). Adding a field to
// snapshots is one line in the table returned by snapshot_fields().
struct SnapshotField {
  using Ids = std::vector<std::uint64_t> Particles::*;
  using Scalars = std::vector<double> Particles::*;
  using Vectors = Vec3Field Particles::*;  // written as (N, 3)
  enum class When { always, acceleration, entropy_rate, energy_rate, gravity };

  const char* gadget_name;
  const char* swift_name;
  std::variant<Ids, Scalars, Vectors> member;
  UnitDims dims;       // in M, L, t ...
  double gamma_power;  // ... times (M L^-3)^(gamma_power * gamma): -1 for A = P / rho^gamma
  const char* description;
  When when = When::always;

  const char* name_in(SnapshotFormat format) const;
  UnitDims dims_for(double gamma) const;
  bool wanted(const SnapshotInfo& info) const;
};

std::span<const SnapshotField> snapshot_fields();

}  // namespace psph
