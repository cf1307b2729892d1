// The gravity sources of a step (gravity/gravity_sources.hpp): gas then collisionless rows, each
// softened by its type's eps (the owned gas only), and the rows of the active particles of both
// sets.
#include <gtest/gtest.h>

#include <stdexcept>

#include "psph/gravity/gravity_sources.hpp"
#include "psph/gravity/softened_pair.hpp"

using namespace psph;
using namespace psph::gravity;

TEST(GravitySources, GasThenCollisionlessWithTheirTypesSoftening) {
  Particles gas;
  hold_optional_fields(gas, {.gravity = true});
  gas.resize(2);
  gas.mass = {1.0, 2.0};
  gas.pos[0] = {0.1, 0.2};
  gas.grav_acc_old = {3.0, 4.0};
  Collisionless c;
  c.resize(3);
  c.type = {4, 1, 4};
  c.mass = {5.0, 6.0, 7.0};
  c.pos[0] = {0.3, 0.4, 0.5};
  c.grav_acc_old = {8.0, 9.0, 10.0};
  const SofteningTable eps{0.5, 0.25, 0.0, 0.0, 0.125, 0.0};
  const GravitySources s = gravity_sources(gas, 2, c, eps);
  EXPECT_EQ(s.num_gas, 2u);
  EXPECT_EQ(s.mass, (std::vector<double>{1, 2, 5, 6, 7}));
  EXPECT_EQ(s.pos[0], (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5}));
  EXPECT_EQ(s.old_acc, (std::vector<double>{3, 4, 8, 9, 10}));
  const double k = spline_support_per_plummer_eps;
  EXPECT_EQ(s.support, (std::vector<double>{k * 0.5, k * 0.5, k * 0.125, k * 0.25, k * 0.125}));
  EXPECT_EQ(s.rows_of(std::vector<std::uint32_t>{1}, std::vector<std::uint32_t>{0, 2}),
            (std::vector<std::uint32_t>{1, 2, 4}));
  // A type present without a softening is refused (the run refuses it earlier, with the key).
  EXPECT_THROW(gravity_sources(gas, 2, c, SofteningTable{0.5, 0.25, 0, 0, 0, 0}),
               std::invalid_argument);
  // On several ranks the gas particles behind the owned ones are ghosts: not sources.
  const GravitySources owned = gravity_sources(gas, 1, c, eps);
  EXPECT_EQ(owned.num_gas, 1u);
  EXPECT_EQ(owned.mass, (std::vector<double>{1, 5, 6, 7}));
  EXPECT_EQ(owned.pos[0], (std::vector<double>{0.1, 0.3, 0.4, 0.5}));
}
