// TaskGroup: tasks run once each, on whichever thread, with the same results as one after the other;
// exceptions reach the caller; groups nest and run from several threads at once. And a solve gives
// the same result, to the last bit, on one thread and on several.

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "calib/Calibration.h"
#include "calib/TaskGroup.h"
#include "session/CsvImport.h"
#include "session/ResultJson.h"
#include "support/DataSets.h"
#include "support/SyntheticCell.h"

using namespace wirecal;
using namespace wirecal::calib;

namespace {

// Restores the thread count when a test ends.
struct Threads {
  explicit Threads(int n) : before(TaskGroup::threads()) { TaskGroup::setThreads(n); }
  ~Threads() { TaskGroup::setThreads(before); }
  int before;
};

// Enough work that the helpers take part.
double work(int i) {
  double s = 0;
  for (int k = 1; k < 20000; ++k)
    s += 1.0 / (k + i);
  return s;
}

}  // namespace

TEST_CASE("task group: every task runs exactly once and writes its own result", "[taskgroup]") {
  for (int threads : {1, 2, 4}) {
    Threads t(threads);
    std::vector<double> out(37, 0.0);
    std::vector<std::atomic<int>> runs(out.size());
    std::mutex m;
    std::set<std::thread::id> ids;
    TaskGroup g;
    for (size_t i = 0; i < out.size(); ++i)
      g.run([&, i] {
        out[i] = work(static_cast<int>(i));
        runs[i].fetch_add(1);
        std::lock_guard lock(m);
        ids.insert(std::this_thread::get_id());
      });
    g.wait();
    for (size_t i = 0; i < out.size(); ++i) {
      CHECK(runs[i].load() == 1);
      CHECK(out[i] == work(static_cast<int>(i)));
    }
    // One thread means the caller alone; never more threads than allowed.
    CHECK(ids.size() <= static_cast<size_t>(threads));
    if (threads == 1) CHECK(*ids.begin() == std::this_thread::get_id());
  }
}

TEST_CASE("task group: a group can be used again after wait, and waits when destroyed", "[taskgroup]") {
  Threads t(2);
  std::atomic<int> sum{0};
  {
    TaskGroup g;
    for (int round = 0; round < 3; ++round) {
      for (int i = 1; i <= 10; ++i)
        g.run([&, i] { sum += i; });
      g.wait();
      CHECK(sum.load() == 55 * (round + 1));
    }
    for (int i = 0; i < 5; ++i)
      g.run([&] {
        work(1);
        ++sum;
      });
  }  // destroyed without wait(): its tasks still finish before it is gone
  CHECK(sum.load() == 170);
}

TEST_CASE("task group: the first task's exception reaches the caller after all tasks ran", "[taskgroup]") {
  for (int threads : {1, 2}) {
    Threads t(threads);
    std::atomic<int> ran{0};
    TaskGroup g;
    for (int i = 0; i < 8; ++i)
      g.run([&, i] {
        work(i);
        ++ran;
        if (i == 3) throw std::runtime_error("task 3");
        if (i == 6) throw std::logic_error("task 6");
      });
    try {
      g.wait();
      FAIL("wait() did not rethrow");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "task 3");
    }
    CHECK(ran.load() == 8);
  }
}

TEST_CASE("task group: nested groups and groups on several threads finish", "[taskgroup]") {
  Threads t(2);
  std::atomic<long> total{0};
  auto outer = [&] {
    TaskGroup g;
    for (int i = 0; i < 6; ++i)
      g.run([&] {
        TaskGroup inner;
        for (int j = 0; j < 4; ++j)
          inner.run([&] { total += 1; });
        inner.wait();
      });
    g.wait();
  };
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c)
    callers.emplace_back([&] {
      for (int rep = 0; rep < 50; ++rep)
        outer();
    });
  for (auto& c : callers)
    c.join();
  CHECK(total.load() == 4L * 50 * 6 * 4);
}

TEST_CASE("task group: a waiting caller runs the queued tasks of a nested group", "[taskgroup]") {
  // One helper takes the outer task, which waits for a nested group of slow tasks: the caller, waiting
  // for the outer task, takes nested tasks from the queue instead of leaving them all to the helper.
  // First more helpers are made than stay active: a posted task must still wake an active one.
  {
    Threads more(4);
    TaskGroup g;
    std::atomic<double> sink{0};
    for (int i = 0; i < 8; ++i)
      g.run([&sink, i] { sink = sink + work(i); });
    g.wait();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the helpers stop spinning and sleep
  Threads t(2);
  const auto caller = std::this_thread::get_id();
  std::atomic<bool> started{false};
  std::atomic<int> on_caller{0}, ran{0};
  TaskGroup outer;
  outer.run([&] {
    TaskGroup inner;
    for (int j = 0; j < 6; ++j)
      inner.run([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (std::this_thread::get_id() == caller) ++on_caller;
        ++ran;
      });
    started = true;  // the nested tasks are queued
    inner.wait();
  });
  // A helper takes it (even when an earlier test made more helpers than are active now).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!started && std::chrono::steady_clock::now() < give_up)
    std::this_thread::yield();
  REQUIRE(started);
  outer.wait();
  CHECK(ran.load() == 6);
  CHECK(on_caller.load() >= 1);
  CHECK(on_caller.load() <= 5);  // the helper runs its own group's tasks too
}

TEST_CASE("task group: a solve on several threads equals the solve on one, to the last bit", "[taskgroup]") {
  auto imported = session::importMeasurementCsvFile(testing::paperData("dual_robot.csv"));
  REQUIRE(std::holds_alternative<session::Session>(imported));
  const Problem paper = std::get<session::Session>(imported).toProblem("KUKA").value();
  testing::CellSpec spec = testing::CellSpec::threeRobots();
  spec.samples_per_point = 25;
  spec.outliers = {{0, 0, 3}, {1, 2, 7}, {2, 1, 0}};
  spec.stale = {{1, 0, 5}};
  const Problem synthetic = testing::makeCell(spec).problem;
  for (const Problem* pb : {&paper, &synthetic}) {
    std::string one;
    {
      Threads t(1);
      one = session::resultToJson(solveCalibration(*pb, {}), *pb);
    }
    for (int threads : {2, 3}) {
      Threads t(threads);
      for (int rep = 0; rep < 5; ++rep)
        CHECK(session::resultToJson(solveCalibration(*pb, {}), *pb) == one);
    }
  }
}
