#include "psph/app/restart_compatibility.hpp"

#include <fmt/format.h>

#include "psph/app/restart_keys.hpp"
#include "psph/core/error.hpp"
#include "psph/timestep/timeline.hpp"

namespace psph {

void check_restart_compatible(const params::ParamSet& params, const RestartSet& set) {
  check_physics_keys(params, set.header.physics_keys, set.dir.string());
  const bool inside_interval = set.run.now < Timeline::ticks;
  const double earliest = inside_interval ? set.run.segment_end : set.run.time;
  if (params.real("TimeMax") < earliest)
    throw InputError(fmt::format(
        "{}: TimeMax: {} is before {}, {} of the restart set {}",
        params.key_location("TimeMax"), params.real("TimeMax"), earliest,
        inside_interval ? "the end of the output interval" : "the time", set.dir.string()));
}

void check_restart_fields(const RestartSet& set, OptionalFields needed) {
  if (set.header.fields != needed)
    throw InputError(fmt::format(
        "{}: OptionalFields: the restart set holds the fields of [{}], but the parameters need "
        "those of [{}]",
        set.dir.string(), to_text(set.header.fields), to_text(needed)));
}

}  // namespace psph
