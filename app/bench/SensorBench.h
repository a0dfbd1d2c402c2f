#pragma once
// Sensor benchmarks of wirecal-bench: reads per second over TCP loopback against the simulator, and
// the latency from a value change in the simulator to the reading reaching a poller subscriber.

#include <string>
#include <utility>
#include <vector>

namespace wirecal::bench {

struct SensorEntry {
  std::string name;
  double median_us = 0;
  int runs = 0;
  std::vector<std::pair<std::string, double>> extra;
};

std::vector<SensorEntry> sensorBenchmarks(bool quick);

}  // namespace wirecal::bench
