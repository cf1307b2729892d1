#pragma once
// The wavevectors of the driving: integer n (k = 2 pi n / L) with n_min <= |n| <= n_max, one of
// each pair +-n (the half space n_x > 0, or n_x = 0 and n_y > 0, or n_x = n_y = 0 and n_z > 0),
// in lexicographic order. A real field sum_n [b_n cos(k.x) + c_n sin(k.x)] needs no more.
#include <array>
#include <vector>

namespace psph {

std::vector<std::array<int, 3>> driven_modes(double n_min, double n_max);

}  // namespace psph
