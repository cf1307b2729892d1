#pragma once
// OutputDir/conservation.txt: one row per step of the conserved totals, in internal units.
// First line: "# " followed by the column names (documented in docs/conservation.md).
#include <cstdio>
#include <filesystem>

#include "psph/hydro/conserved_totals.hpp"

namespace psph {

// Energy that crossed the system's boundary since the start of the run (all ranks): the work of
// the turbulence driving (E_in) and the energy removed (E_out: the viscous heating an isothermal
// gas discards). E_tot - E_in + E_out is conserved.
struct EnergyExchange {
  double in = 0.0, out = 0.0;
};

class ConservationLog {
 public:
  explicit ConservationLog(const std::filesystem::path& file);  // creates it (root rank only)
  ~ConservationLog();
  ConservationLog(const ConservationLog&) = delete;
  ConservationLog& operator=(const ConservationLog&) = delete;

  void append(long step, double time, double dt, const ConservedTotals& totals,
              EnergyExchange exchange = {});

 private:
  std::FILE* file_;
};

}  // namespace psph
