#pragma once
// Continuing OutputDir/conservation.txt on restart. ConservationLog starts a new file, so the
// restarted run writes the earlier rows into it again: those up to the restart set's step (the
// rows after it belong to the part of the run that was lost). The log prints 17 significant
// digits, so the values read back are exactly those logged and the rows come out the same.
#include <filesystem>
#include <vector>

#include "psph/app/conservation_log.hpp"
#include "psph/hydro/conserved_totals.hpp"

namespace psph {

struct ConservationRow {
  long step;
  double time, dt;
  ConservedTotals totals;
  EnergyExchange exchange;
};

// The rows of file with step <= last_step, in file order; none if the file does not exist.
// Reading stops at the first line that is not a complete row (a write cut off by a crash).
std::vector<ConservationRow> read_conservation_rows(const std::filesystem::path& file,
                                                    long last_step);

}  // namespace psph
