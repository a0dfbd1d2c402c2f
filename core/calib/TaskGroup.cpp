#include "calib/TaskGroup.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

namespace wirecal::calib {

namespace {

using Task = TaskGroup::Task;
using Clock = std::chrono::steady_clock;

// How long an idle helper keeps looking for work before it sleeps, and how long a waiting caller
// looks at its task before it sleeps: a solve's parallel phases follow each other within tens of
// microseconds, and waking a sleeping thread costs about as much as a small task.
constexpr auto kSpin = std::chrono::microseconds(200);

void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins until done() or kSpin has passed; true when done.
template <class Done>
bool spinUntil(Done&& done) {
  const auto until = Clock::now() + kSpin;
  for (unsigned i = 1;; ++i) {
    if (done()) return true;
    cpuRelax();
    if (i % 64 == 0 && Clock::now() > until) return false;
  }
}

// Takes m, trying for a while before blocking: what runs under it is a few dozen instructions, and a
// thread that blocks on a taken mutex sleeps in the kernel, and wakes, for microseconds (the one that
// releases it then pays for the wake-up too).
void lockSpinning(std::unique_lock<std::mutex>& lock) {
  for (int i = 0; i < 512; ++i) {
    if (lock.try_lock()) return;
    cpuRelax();
  }
  lock.lock();
}
std::unique_lock<std::mutex> spinningLock(std::mutex& m) {
  std::unique_lock<std::mutex> lock(m, std::defer_lock);
  lockSpinning(lock);
  return lock;
}

int initialThreads() {
  if (const char* env = std::getenv("WIRECAL_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && n >= 1 && n <= 256) return static_cast<int>(n);
  }
  // A solve has at most a dozen tasks at a time (its point fits, the split-half check's fits): more
  // than 8 threads would only wait.
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

// The process-wide helpers. A task's state changes under the mutex, so that a task taken from the
// queue is never also run by its group's caller, and a group that saw its last task done may be
// destroyed at once: a helper touches nothing of a task after marking it done.
class Pool {
 public:
  static Pool& get() {
    static Pool pool;
    return pool;
  }

  int threads() const { return threads_.load(std::memory_order_relaxed); }

  void setThreads(int n) {
    {
      const auto lock = spinningLock(m_);
      threads_.store(std::max(1, n), std::memory_order_relaxed);
    }
    wake_.notify_all();
  }

  // False when there are no helpers to give it to.
  bool post(Task* t) {
    bool inactive_helpers = false;
    {
      const auto lock = spinningLock(m_);
      const int want = threads() - 1;
      if (want <= 0) return false;
      while (static_cast<int>(helpers_.size()) < want) {
        const int index = static_cast<int>(helpers_.size());
        helpers_.emplace_back([this, index] { helperLoop(index); });
      }
      inactive_helpers = static_cast<int>(helpers_.size()) > want;
      queue_.push_back(t);
      t->posted = true;
      queued_.fetch_add(1, std::memory_order_release);
    }
    // With fewer threads set than helpers made, one woken helper may be an inactive one, which only
    // goes back to sleep: all are woken then.
    if (inactive_helpers)
      wake_.notify_all();
    else
      wake_.notify_one();
    return true;
  }

  // One of g's tasks that no helper has started, marked started; the latest posted first (the
  // helpers take the earliest), so the caller and the helpers meet in the middle.
  Task* reclaim(const TaskGroup* g) {
    const auto lock = spinningLock(m_);
    for (auto it = queue_.rbegin(); it != queue_.rend(); ++it)
      if ((*it)->group == g) {
        Task* t = *it;
        queue_.erase(std::next(it).base());
        queued_.fetch_sub(1, std::memory_order_relaxed);
        t->state.store(1, std::memory_order_relaxed);
        return t;
      }
    return nullptr;
  }

  // Waits until t is done. Meanwhile the caller runs tasks of other groups that no thread has
  // started (the earliest first, as the helpers do): a task that waits for a nested group of its
  // own would otherwise leave that group's tasks to a single thread while the caller only watches.
  void await(const Task& t) {
    for (;;) {
      if (t.state.load(std::memory_order_acquire) == 2) return;
      if (queued_.load(std::memory_order_acquire) != 0) {
        if (Task* other = takeEarliest()) {
          run(*other);
          continue;
        }
      }
      if (spinUntil([&] {
            return t.state.load(std::memory_order_acquire) == 2 ||
                   queued_.load(std::memory_order_acquire) != 0;
          }))
        continue;
      auto lock = spinningLock(m_);
      done_.wait(lock, [&] { return t.state.load(std::memory_order_relaxed) == 2; });
      return;
    }
  }

  ~Pool() {
    {
      const auto lock = spinningLock(m_);
      stop_ = true;
      queued_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    for (auto& h : helpers_)
      h.join();
  }

 private:
  Pool() : threads_(initialThreads()) {}

  bool active(int index) const { return index + 1 < threads(); }

  // The earliest queued task of any group, marked started; nullptr when the queue is empty. The
  // caller holds the lock.
  Task* popEarliest() {
    if (queue_.empty()) return nullptr;
    Task* t = queue_.front();
    queue_.pop_front();
    queued_.fetch_sub(1, std::memory_order_relaxed);
    t->state.store(1, std::memory_order_relaxed);
    return t;
  }
  Task* takeEarliest() {
    const auto lock = spinningLock(m_);
    return popEarliest();
  }

  // Runs a task taken from the queue and marks it done under the lock, waking its group's caller.
  void run(Task& t) {
    try {
      t.fn();
    } catch (...) {
      t.error = std::current_exception();
    }
    const auto lock = spinningLock(m_);
    t.state.store(2, std::memory_order_release);
    done_.notify_all();
  }

  void helperLoop(int index) {
    auto lock = spinningLock(m_);
    for (;;) {
      if (stop_) return;
      if (!queue_.empty() && active(index)) {
        Task* t = popEarliest();
        lock.unlock();
        run(*t);
        lockSpinning(lock);
        continue;
      }
      lock.unlock();
      spinUntil([&] { return queued_.load(std::memory_order_acquire) != 0; });
      lockSpinning(lock);
      wake_.wait(lock, [&] { return stop_ || (!queue_.empty() && active(index)); });
    }
  }

  mutable std::mutex m_;
  std::condition_variable wake_, done_;
  std::deque<Task*> queue_;
  std::atomic<size_t> queued_{0};  // queue_.size(), read without the lock while spinning
  std::vector<std::thread> helpers_;
  bool stop_ = false;
  std::atomic<int> threads_;
};

void execute(Task& t) {
  try {
    t.fn();
  } catch (...) {
    t.error = std::current_exception();
  }
  t.state.store(2, std::memory_order_release);
}

}  // namespace

int TaskGroup::threads() {
  return Pool::get().threads();
}

void TaskGroup::setThreads(int n) {
  Pool::get().setThreads(n);
}

void TaskGroup::run(std::function<void()> fn) {
  Task& t = tasks_.emplace_back();
  t.fn = std::move(fn);
  t.group = this;
  Pool::get().post(&t);
}

void TaskGroup::wait() {
  Pool& pool = Pool::get();
  while (Task* t = pool.reclaim(this))
    execute(*t);
  for (Task& t : tasks_)
    if (!t.posted && t.state.load(std::memory_order_relaxed) == 0) {
      t.state.store(1, std::memory_order_relaxed);
      execute(t);
    }
  std::exception_ptr first;
  for (Task& t : tasks_) {
    pool.await(t);
    if (t.error && !first) first = t.error;
  }
  tasks_.clear();
  if (first) std::rethrow_exception(first);
}

TaskGroup::~TaskGroup() {
  try {
    wait();
  } catch (...) {
  }
}

}  // namespace wirecal::calib
