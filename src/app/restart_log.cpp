#include "psph/app/restart_log.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

namespace psph {

namespace {

// The 16 columns of a row (docs/conservation.md): time E_tot E_kin E_th px py pz Lx Ly Lz
// S_tot step dt E_in E_out E_pot.
std::optional<ConservationRow> parse_row(std::string_view line) {
  std::array<double, 16> v{};
  long step = 0;
  const char* at = line.data();
  const char* const end = line.data() + line.size();
  for (std::size_t k = 0; k < v.size(); ++k) {
    while (at < end && *at == ' ') ++at;
    const auto r = k == 11 ? std::from_chars(at, end, step) : std::from_chars(at, end, v[k]);
    if (r.ec != std::errc() || (r.ptr != end && *r.ptr != ' ')) return std::nullopt;
    at = r.ptr;
  }
  if (at != end) return std::nullopt;
  ConservationRow row{step, v[0], v[12], {}, {}};
  row.totals.total = v[1], row.totals.kinetic = v[2], row.totals.thermal = v[3];
  row.totals.momentum = {v[4], v[5], v[6]};
  row.totals.angular_momentum = {v[7], v[8], v[9]};
  row.totals.entropy = v[10];
  row.exchange = {v[13], v[14]};
  row.totals.potential = v[15];
  return row;
}

}  // namespace

std::vector<ConservationRow> read_conservation_rows(const std::filesystem::path& file,
                                                    long last_step) {
  std::vector<ConservationRow> rows;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with('#')) continue;
    const std::optional<ConservationRow> row = parse_row(line);
    if (!row) break;
    if (row->step <= last_step) rows.push_back(*row);
  }
  return rows;
}

}  // namespace psph
