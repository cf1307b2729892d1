#pragma once
// TypeOfOpeningCriterion: which tree nodes a gravity walk accepts (tree_gravity.hpp). The values
// are the parameter file's codes (as GADGET-2's).
namespace psph::gravity {

enum class OpeningCriterion {
  geometric = 0,  // Barnes & Hut (1986): l / r < theta
  relative = 1,   // GADGET-2 (Springel 2005, eq. 18): G M l^2 / r^4 < alpha |a_old|
};

}  // namespace psph::gravity
