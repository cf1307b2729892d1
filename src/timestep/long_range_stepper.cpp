#include "psph/timestep/long_range_stepper.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "psph/core/error.hpp"

namespace psph {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// v[a][i] += acc[a][i] * dt for i < n.
void add_scaled(Vec3Field& v, const Vec3Field& acc, std::size_t n, double dt) {
  for (int a = 0; a < 3; ++a)
    for (std::size_t i = 0; i < n; ++i) v[a][i] += acc[a][i] * dt;
}

// Adds the largest |a_pm|, the mass, m v and m v^2 of particles [0, n) to the totals.
template <class P>
void add_totals(const P& p, std::size_t n, double& max_acc, std::array<double, 5>& sums) {
  for (std::size_t i = 0; i < n; ++i) {
    max_acc = std::max(max_acc, std::hypot(p.acc_pm[0][i], p.acc_pm[1][i], p.acc_pm[2][i]));
    const double m = p.mass[i];
    sums[0] += m;
    for (int a = 0; a < 3; ++a) {
      sums[1 + a] += m * p.vel[a][i];
      sums[4] += m * p.vel[a][i] * p.vel[a][i];
    }
  }
}

}  // namespace

double LongRangeStepRequest::dt() const { return std::min({growth, acceleration, displacement}); }

const char* LongRangeStepRequest::criterion() const {
  if (growth <= acceleration && growth <= displacement) return "growth";
  return acceleration <= displacement ? "acceleration" : "displacement";
}

LongRangeStepRequest long_range_step_request(const LongRangeStepConfig& cfg, double mass,
                                             double max_acc_pm, const double (&momentum)[3],
                                             double twice_kinetic) {
  LongRangeStepRequest r{infinity, infinity, infinity};
  const double eta = cfg.accuracy, r_s = cfg.split_scale;
  const double rho_bar = mass / cfg.volume;
  // A linear mode xi grows at most at gamma^2 = 4 pi G rho_bar (pressureless; Binney & Tremaine
  // 2008, eq. 5.20), its acceleration gamma^2 xi: eq. 34's a dt^2 / 2 <= eta xi.
  if (rho_bar > 0.0 && cfg.g > 0.0)
    r.growth = std::sqrt(2.0 * eta / (4.0 * std::numbers::pi * cfg.g * rho_bar));
  // Springel 2005, eq. 34 with r_s, the scale over which the long-range field changes, for eps.
  if (max_acc_pm > 0.0) r.acceleration = std::sqrt(2.0 * eta * r_s / max_acc_pm);
  if (mass > 0.0) {
    double mean_sq = 0.0;
    for (const double q : momentum) mean_sq += (q / mass) * (q / mass);
    const double v_rms = std::sqrt(std::max(twice_kinetic / mass - mean_sq, 0.0));
    // No typical particle moves more than f r_s relative to the mean flow in one PM step.
    if (v_rms > 0.0) r.displacement = cfg.displacement * r_s / v_rms;
  }
  return r;
}

LongRangeStepper::LongRangeStepper(const LongRangeStepConfig& cfg, const Reductions& reductions)
    : cfg_(cfg), reductions_(&reductions) {}

int LongRangeStepper::bin() const {
  if (!open()) return Timeline::max_bin;
  return std::countr_zero(static_cast<std::uint64_t>(end_ - begin_));
}

void LongRangeStepper::restore(Tick begin, Tick end) {
  begin_ = begin;
  end_ = end;
}

double LongRangeStepper::since_middle(const Timeline& timeline, Tick now) const {
  return timeline.duration(begin_, now) - 0.5 * timeline.duration(begin_, end_);
}

void LongRangeStepper::close(Particles& p, std::size_t owned, Collisionless& c,
                             const Timeline& timeline) {
  const double half = 0.5 * timeline.duration(begin_, end_);
  add_scaled(p.vel, p.acc_pm, owned, half);
  add_scaled(p.vel_pred, p.acc_pm, owned, half);
  add_scaled(c.vel, c.acc_pm, c.size(), half);
  begin_ = end_;
}

int LongRangeStepper::requested_bin(const Particles& p, std::size_t owned,
                                    const Collisionless& c, const Timeline& timeline,
                                    Tick now) const {
  double max_acc = 0.0;
  std::array<double, 5> sums{};
  add_totals(p, owned, max_acc, sums);
  add_totals(c, c.size(), max_acc, sums);
  max_acc = reductions_->max(max_acc);
  reductions_->sum_each(sums);
  const LongRangeStepRequest r =
      long_range_step_request(cfg_, sums[0], max_acc, {sums[1], sums[2], sums[3]}, sums[4]);
  const double dt = std::min(r.dt(), cfg_.max_dt);
  if (!(dt >= cfg_.min_dt))
    throw RunError(fmt::format(
        "the long-range (PM) step {:.6g} at time {:.9g} is below MinSizeTimestep {:.6g} ({} "
        "criterion; largest |a_pm| = {:.6g}, r_s = {:.6g})",
        dt, timeline.time(now), cfg_.min_dt, r.criterion(), max_acc, cfg_.split_scale));
  return timeline.requested_bin(dt, now, [] { return std::string("the long-range (PM) step"); });
}

int LongRangeStepper::start(Particles& p, std::size_t owned, Collisionless& c,
                            const Timeline& timeline, Tick now) {
  const int bin = requested_bin(p, owned, c, timeline, now);
  begin_ = now;
  end_ = now + Timeline::step(bin);
  const double half = 0.5 * timeline.duration(begin_, end_);
  add_scaled(p.vel, p.acc_pm, owned, half);
  add_scaled(c.vel, c.acc_pm, c.size(), half);
  return bin;
}

void LongRangeStepper::predict(Particles& p, std::span<const std::uint32_t> which,
                               const Timeline& timeline, Tick now) const {
  const double since = since_middle(timeline, now);
  for (const std::uint32_t i : which)
    for (int a = 0; a < 3; ++a) p.vel_pred[a][i] += p.acc_pm[a][i] * since;
}

void LongRangeStepper::drift(Particles& p, double dt) const {
  add_scaled(p.vel_pred, p.acc_pm, p.size(), dt);
}

void LongRangeStepper::add_to_velocities(Vec3Field& v, const Collisionless& c,
                                         const Timeline& timeline, Tick now) const {
  if (!open()) return;
  add_scaled(v, c.acc_pm, c.size(), since_middle(timeline, now));
}

}  // namespace psph
