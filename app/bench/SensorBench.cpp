#include "SensorBench.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>

#include "sensor/Poller.h"
#include "sensor/SimServer.h"

namespace wirecal::bench {

namespace {

using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

// The in-process simulator on a free loopback port, started (a benchmark without it is void).
void startSim(sensor::SimServer& sim) {
  std::string error;
  if (!sim.start(&error)) {
    std::cerr << "wirecal-bench: " << error << "\n";
    std::abort();
  }
}

SensorEntry latency(int poll_interval_ms, int changes) {
  using namespace sensor;
  SimOptions o;
  o.port = 0;
  o.length_mm = 1000;
  SimServer sim(o);
  startSim(sim);
  SensorConfig c;
  c.port = sim.port();
  c.poll_interval_ms = poll_interval_ms;
  c.max_jump_mm = 0;
  SensorPoller poller(makeModbusSensor(c), c);
  std::mutex m;
  std::condition_variable cv;
  double expected = 1000;
  Clock::time_point changed_at, seen_at;
  bool seen = true;
  poller.subscribe([&](const SensorUpdate& u) {
    if (!u.reading) return;
    std::lock_guard l(m);
    if (!seen && u.reading->length_mm == expected) {
      seen_at = Clock::now();
      seen = true;
      cv.notify_all();
    }
  });
  poller.start();
  std::vector<double> us;
  for (int i = 0; i < changes; ++i) {
    // Change at a random phase of the poll cycle.
    std::this_thread::sleep_for(
        std::chrono::microseconds(1000 + (i * 7919) % (poll_interval_ms * 1000 + 1000)));
    std::unique_lock l(m);
    expected = 1000 + 10 * ((i % 2) + 1);
    seen = false;
    changed_at = Clock::now();
    sim.setLength(expected);
    if (!cv.wait_for(l, std::chrono::seconds(2), [&] { return seen; })) {
      std::cerr << "wirecal-bench: the poller did not see a change within 2 s\n";
      std::abort();
    }
    us.push_back(std::chrono::duration<double, std::micro>(seen_at - changed_at).count());
  }
  poller.stop();
  SensorEntry e{
      "sensor/latency_poll_" + std::to_string(poll_interval_ms) + "ms", percentile(us, 0.5), changes, {}};
  e.extra = {{"p50_us", percentile(us, 0.5)}, {"p99_us", percentile(us, 0.99)}};
  return e;
}

}  // namespace

std::vector<SensorEntry> sensorBenchmarks(bool quick) {
  using namespace sensor;
  std::vector<SensorEntry> out;
  {
    SimOptions o;
    o.port = 0;
    SimServer sim(o);
    startSim(sim);
    SensorConfig c;
    c.port = sim.port();
    auto s = makeModbusSensor(c);
    Fault f;
    if (!s->open(f)) std::abort();
    const double seconds = quick ? 0.3 : 2.0;
    std::vector<double> us;
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < seconds) {
      const auto a = Clock::now();
      if (!s->read(f)) std::abort();
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    SensorEntry e{"sensor/tcp_reads", percentile(us, 0.5), static_cast<int>(us.size()), {}};
    e.extra = {{"reads_per_s", static_cast<double>(us.size()) / elapsed}, {"p99_us", percentile(us, 0.99)}};
    out.push_back(e);
  }
  out.push_back(latency(0, quick ? 30 : 300));
  out.push_back(latency(20, quick ? 20 : 100));
  return out;
}

}  // namespace wirecal::bench
