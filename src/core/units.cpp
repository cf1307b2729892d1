#include "psph/core/units.hpp"

#include "psph/core/constants.hpp"

namespace psph {

Units default_units() {
  return Units{constants::kiloparsec_cm, 1.0e10 * constants::solar_mass_g, constants::km_cm};
}

}  // namespace psph
