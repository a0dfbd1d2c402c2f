#pragma once
// Fault detection of the robust point fit (wirecal-bench robust/...): seeded synthetic points, each
// with 5 to 40 samples, noise 0.05 to 1 mm, up to 35 % faulty wire lengths and some repeated
// (stale) readings, in four teach layouts. What is measured against the known truth: the share of
// gross faults (over 8 noise sd) kept in the fit, the clean samples rejected, the fits ending over
// 20 mm from the point (on the nearer side for a mirror pair), and how often a mirror is reported.

#include <string>
#include <utility>
#include <vector>

namespace wirecal::bench {

struct RobustEntry {
  std::string name;
  int fits = 0;
  std::vector<std::pair<std::string, double>> extra;
};

// One entry per layout: cap (poses on a spherical cap), flat (one plane), flat_2mm (a 2 mm slab),
// slab_30mm. `cases` points in all, a quarter per layout.
std::vector<RobustEntry> robustBenchmarks(int cases);

}  // namespace wirecal::bench
