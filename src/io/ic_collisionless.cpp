#include "psph/io/ic_collisionless.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "psph/io/hdf5_handle.hpp"
#include "psph/io/hdf5_input_error.hpp"
#include "psph/io/hdf5_read.hpp"
#include "psph/io/ic_group_rows.hpp"
#include "psph/io/row_range.hpp"

namespace psph {

namespace {

constexpr int first_collisionless_type = 1, last_collisionless_type = 5;  // GADGET's

// This rank's share of the group of one type, each dataset one step agreed by all ranks (so the
// error reported is that of the first bad dataset and, in it, of the lowest rank: a serial
// read's).
Collisionless read_type(const h5::Location& group, int type, const IcHeader& header,
                        const Ranks& ranks) {
  GroupRows s{group, type, 0, 0, 0, {}};
  Collisionless c;
  ranks.all_or_none([&] {
    s.total = h5::rows_of(group, "ParticleIDs");
    const RowRange share = even_share(s.total, ranks.rank(), ranks.size());
    s.first = share.first, s.count = share.count;
    read_group_ids(s, header);
  });
  if (s.total == 0) return c;  // an empty group: no other dataset needed
  c.resize(s.ids.size());
  c.id = s.ids;
  std::fill(c.type.begin(), c.type.end(), static_cast<std::uint8_t>(type));
  ranks.all_or_none([&] { read_group_vector(s, "Coordinates", c.pos); });
  ranks.all_or_none([&] { read_group_vector(s, "Velocities", c.vel); });
  ranks.all_or_none([&] { c.mass = read_group_masses(s, header); });
  return c;
}

}  // namespace

Collisionless read_collisionless_types(const h5::Location& root, const IcHeader& header,
                                       const Ranks& ranks) {
  Collisionless all;
  for (int k = first_collisionless_type; k <= last_collisionless_type; ++k) {
    const std::string name = "PartType" + std::to_string(k);
    h5::Group group;
    bool present = false;
    ranks.all_or_none([&] {
      const std::uint64_t counted = header.count_of_type[k];
      present = h5::has_member(root, name);
      if (!present && counted > 0)
        h5::fail(root.file, root.child(name),
                 fmt::format("missing group, but the Header counts {} particles of type {}",
                             counted, k));
      if (present) group = h5::open_group(root, name);
    });
    if (!present) continue;
    all.append(
        read_type(h5::Location{group.get(), root.file, root.child(name)}, k, header, ranks));
  }
  return all;
}

}  // namespace psph
