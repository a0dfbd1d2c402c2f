#pragma once
// A child process for integration tests: started with arguments, stdout read line by line with a
// timeout, stopped with a signal. Used to run the simulator, socat and independent Modbus tools.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace wirecal::testing {

class ChildProcess {
 public:
  ChildProcess() = default;
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Starts argv[0] (searched in PATH) with the arguments; stdout (and stderr when merge_stderr) are
  // read through readLine. False if it cannot be started.
  bool start(const std::vector<std::string>& argv, bool merge_stderr = false);
  // The next line of output, or nullopt after timeout or at end of output.
  std::optional<std::string> readLine(std::chrono::milliseconds timeout);
  // Reads lines until one contains `needle`; returns it.
  std::optional<std::string> waitFor(const std::string& needle, std::chrono::milliseconds timeout);
  // Sends a signal and waits for the exit; returns the exit status as from waitpid (or -1).
  int stop(int signal_number = 15);
  int pid() const { return pid_; }
  bool running();

 private:
  int pid_ = -1;
  int out_fd_ = -1;
  std::string buffer_;
};

// A virtual serial cable: socat linking two pseudo-terminals, reachable as a() and b() (symbolic links
// in a private temporary folder). ok() is false when socat is missing or the links did not appear.
class PseudoTerminalPair {
 public:
  PseudoTerminalPair();
  bool ok() const { return ok_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

 private:
  ChildProcess socat_;
  std::string a_, b_;
  bool ok_ = false;
};

// Runs a command line through the shell and returns (exit code, merged output).
struct CommandResult {
  int code = -1;
  std::string out;
};
CommandResult runCommand(const std::string& command);

// The last line of a command's output that says something (not empty, not an "imported ..." progress
// line): the id `session import` prints, say.
std::string lastLine(const std::string& out);

}  // namespace wirecal::testing
