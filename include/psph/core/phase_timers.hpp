#pragma once
// Wall-clock time per named phase of the step pipeline ("tree", "density", "force", ...),
// accumulated over the run and reported at the end.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace psph {

class PhaseTimers {
 public:
  // Runs f() and adds its wall time to the phase called name.
  template <class F>
  void time(const std::string& name, F&& f) {
    const auto start = std::chrono::steady_clock::now();
    std::forward<F>(f)();
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - start;
    slot(name) += dt.count();
  }
  const std::vector<std::pair<std::string, double>>& totals() const { return totals_; }

 private:
  double& slot(const std::string& name) {
    for (auto& [n, t] : totals_)
      if (n == name) return t;
    return totals_.emplace_back(name, 0.0).second;
  }
  std::vector<std::pair<std::string, double>> totals_;
};

}  // namespace psph
