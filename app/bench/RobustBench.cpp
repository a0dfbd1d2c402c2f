#include "RobustBench.h"

#include <cmath>
#include <random>
#include <set>

#include "calib/Multilateration.h"

namespace wirecal::bench {

using geometry::Vec3;

std::vector<RobustEntry> robustBenchmarks(int cases) {
  const char* names[4] = {"robust/layout_cap", "robust/layout_flat", "robust/layout_flat_2mm",
                          "robust/layout_slab_30mm"};
  struct Tally {
    long fits = 0, gross = 0, missed = 0, clean = 0, false_rejections = 0, far = 0, mirrors = 0;
  };
  Tally tally[4];
  for (int c = 0; c < cases; ++c) {
    std::mt19937 rng(1000 + static_cast<unsigned>(c));
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> u(0, 1);
    const int counts[] = {5, 6, 8, 10, 12, 14, 20, 40};
    const int n = counts[c % 8];
    const double noise = (c / 8) % 3 == 0 ? 0.05 : (c / 8) % 3 == 1 ? 0.3 : 1.0;
    const int layout = (c / 24) % 4;
    const Vec3 p(800 + 400 * u(rng), -300 + 600 * u(rng), 200 + 600 * u(rng));
    const Vec3 axis = (-p).normalized();
    const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    calib::PointData pd;
    pd.point = 1;
    const double fault_rate = u(rng) < 0.3 ? 0 : 0.35 * u(rng);
    std::set<int> gross, faulty;
    for (int j = 0; j < n; ++j) {
      Vec3 t;
      if (layout == 0) {
        const Vec3 d = (axis + 0.8 * (u(rng) - 0.5) * e1 + 0.8 * (u(rng) - 0.5) * e2).normalized();
        t = p + (300 + 600 * u(rng)) * d;
      } else {
        const double thickness = layout == 1 ? 0 : layout == 2 ? 2 : 30;
        t = p + 600 * axis + (u(rng) - 0.5) * 700 * e1 + (u(rng) - 0.5) * 700 * e2 +
            (u(rng) - 0.5) * thickness * axis;
      }
      calib::Observation o;
      o.sample = j + 1;
      o.tcp_mm = t;
      o.wire_length_mm = (t - p).norm() + noise * g(rng);
      if (u(rng) < fault_rate) {
        const double sign = u(rng) < 0.5 ? -1 : 1;
        const double size = (1 + 40 * u(rng)) * (u(rng) < 0.5 ? 1 : noise * 3);
        o.wire_length_mm += sign * size;
        faulty.insert(j + 1);
        if (size > 8 * noise) gross.insert(j + 1);
      }
      if (j > 0 && u(rng) < 0.05) {  // the sensor repeated its last reading
        o.wire_length_mm = pd.samples.back().wire_length_mm;
        faulty.insert(j + 1);
        gross.insert(j + 1);
      }
      pd.samples.push_back(o);
    }
    // Scored only where at least 5 clean samples can determine the point.
    if (n - static_cast<int>(faulty.size()) < 5) continue;
    Tally& t = tally[layout];
    ++t.fits;
    t.gross += static_cast<long>(gross.size());
    t.clean += n - static_cast<long>(faulty.size());
    const auto r = calib::fitPoint(pd, calib::MultilaterationOptions{});
    if (r.ambiguous()) ++t.mirrors;
    if (!r.candidates[0].ok) {
      ++t.far;
      t.missed += static_cast<long>(gross.size());
      continue;
    }
    const calib::PointFit* best = &r.candidates[0];
    for (const auto& f : r.candidates)
      if ((f.position_mm - p).norm() < (best->position_mm - p).norm()) best = &f;
    if ((best->position_mm - p).norm() > 20) ++t.far;
    std::set<int> rejected;
    for (int s : best->rejected())
      rejected.insert(s);
    for (int s : gross)
      if (!rejected.count(s)) ++t.missed;
    for (int s : rejected)
      if (!faulty.count(s)) ++t.false_rejections;
  }
  std::vector<RobustEntry> out;
  for (int l = 0; l < 4; ++l) {
    const Tally& t = tally[l];
    RobustEntry e;
    e.name = names[l];
    e.fits = static_cast<int>(t.fits);
    const auto pct = [](long a, long b) {
      return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0;
    };
    e.extra = {{"gross_faults_kept_percent", pct(t.missed, t.gross)},
               {"clean_rejected_percent", pct(t.false_rejections, t.clean)},
               {"fits_over_20mm_percent", pct(t.far, t.fits)},
               {"mirror_reported_percent", pct(t.mirrors, t.fits)}};
    out.push_back(e);
  }
  return out;
}

}  // namespace wirecal::bench
