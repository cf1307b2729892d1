#pragma once
// TreePM's run settings: the mesh (PMGridSize), the split at r_s = ASMTH L / PMGridSize and the
// cut-off r_cut = RCUT r_s, and the PM step's MaxRMSDisplacementFac, GADGET-2's parameters and
// defaults (docs/gravity.md).
#include "psph/gravity/force_split.hpp"
#include "psph/gravity/mass_assignment.hpp"

namespace psph::gravity {

struct TreePmSettings {
  int grid = 0;              // PMGridSize
  double asmth = 1.25;       // TreePMSplitScale: r_s in mesh cells
  double rcut = 4.5;         // TreePMCutoff: r_cut in units of r_s
  MassAssignment assignment = MassAssignment::tsc;
  bool interlace = true;     // two meshes half a cell apart (pm_mesh.hpp)
  double max_rms_displacement = 0.2;  // MaxRMSDisplacementFac of the PM step, in units of r_s
};

inline ForceSplit force_split(const TreePmSettings& s, double side) {
  const double r_s = s.asmth * side / s.grid;
  return {r_s, s.rcut * r_s};
}

}  // namespace psph::gravity
