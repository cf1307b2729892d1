#pragma once
// Whether a parameter file may continue a restart set, checked before anything is written.
#include "psph/app/restart_set.hpp"
#include "psph/params/param_set.hpp"

namespace psph {

// Throws psph::InputError naming the parameter file, line and key: a physics key differs from
// the set's (check_physics_keys), or TimeMax is before the end of the output interval the set
// is in (before the set's time when it was written at the end of an interval). TimeMax may
// otherwise move later or earlier, and TimeBetSnapshot change from the next interval on.
void check_restart_compatible(const params::ParamSet& params, const RestartSet& set);

// Throws psph::InputError naming the set when its particles hold other optional fields than
// `needed`, those of the continuing run's physics (RunSetup::fields): a restart continues the
// physics it saved, and a field it lacks, such as the gravity's |a_old| that steers the
// opening criterion, cannot be made up. Unreachable through a parameter file whose physics keys
// pass check_restart_compatible; it guards the set's own consistency.
void check_restart_fields(const RestartSet& set, OptionalFields needed);

}  // namespace psph
