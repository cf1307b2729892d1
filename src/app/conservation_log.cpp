#include "psph/app/conservation_log.hpp"

#include <fmt/format.h>

#include "psph/core/error.hpp"

namespace psph {

ConservationLog::ConservationLog(const std::filesystem::path& file)
    : file_(std::fopen(file.c_str(), "w")) {
  if (!file_) throw RunError(fmt::format("{}: cannot create the conservation log", file.string()));
  std::fputs("# time E_tot E_kin E_th px py pz Lx Ly Lz S_tot step dt E_in E_out E_pot\n", file_);
}

ConservationLog::~ConservationLog() { std::fclose(file_); }

void ConservationLog::append(long step, double time, double dt, const ConservedTotals& t,
                             EnergyExchange exchange) {
  fmt::print(file_, "{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} "
                    "{:.17g} {:.17g} {} {:.17g} {:.17g} {:.17g} {:.17g}\n",
             time, t.total, t.kinetic, t.thermal, t.momentum[0], t.momentum[1], t.momentum[2],
             t.angular_momentum[0], t.angular_momentum[1], t.angular_momentum[2], t.entropy, step,
             dt, exchange.in, exchange.out, t.potential);
  std::fflush(file_);
}

}  // namespace psph
