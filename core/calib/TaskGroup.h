#pragma once
// Independent pieces of one solve run side by side on the machine's cores. Plain C++, no Qt.
//
// A TaskGroup hands its tasks to a small process-wide set of helper threads (one fewer than the
// cores). wait() runs on the caller every task no helper has started yet, then waits for the rest,
// running meanwhile any queued task of another group (a nested group's, say), so a group never needs
// a free helper: with one core, or while the helpers serve another solve, the tasks simply run one
// after the other on the caller. Tasks must not depend on each other or on the
// thread that runs them; each writes only its own output. Results are therefore the same whichever
// thread runs what.

#include <atomic>
#include <deque>
#include <exception>
#include <functional>

namespace wirecal::calib {

class TaskGroup {
 public:
  TaskGroup() = default;
  TaskGroup(const TaskGroup&) = delete;
  TaskGroup& operator=(const TaskGroup&) = delete;
  ~TaskGroup();  // waits (and drops a task's exception: call wait() to see it)

  // Queues fn; a helper may start it at once.
  void run(std::function<void()> fn);
  // Runs the tasks not yet started, waits for all, and rethrows the first exception a task threw.
  void wait();

  // The threads a group may use, the caller's included: the machine's cores (at most 8) unless set (at
  // least 1). The environment variable WIRECAL_THREADS (1-256), read at first use, sets it too (1: no
  // helpers at all).
  static int threads();
  static void setThreads(int n);

  struct Task {
    std::function<void()> fn;
    const TaskGroup* group = nullptr;
    bool posted = false;        // handed to the helpers
    std::atomic<int> state{0};  // 0 not started, 1 started, 2 done
    std::exception_ptr error;
  };

 private:
  std::deque<Task> tasks_;
};

}  // namespace wirecal::calib
