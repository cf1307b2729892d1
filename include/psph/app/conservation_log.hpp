#pragma once
// OutputDir/conservation.txt: one row per step of the conserved totals, in internal units.
// First line: "# " followed by the column names (documented in docs/conservation.md).
#include <cstdio>
#include <filesystem>

#include "psph/hydro/conserved_totals.hpp"

namespace psph {

class ConservationLog {
 public:
  explicit ConservationLog(const std::filesystem::path& file);  // creates it (root rank only)
  ~ConservationLog();
  ConservationLog(const ConservationLog&) = delete;
  ConservationLog& operator=(const ConservationLog&) = delete;

  void append(long step, double time, double dt, const ConservedTotals& totals);

 private:
  std::FILE* file_;
};

}  // namespace psph
