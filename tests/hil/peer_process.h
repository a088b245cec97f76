// A peer program (candump, cangen, python-can) run beside the port: started with its output in a
// pipe, read while it runs, stopped by its own pid. Test-only code; it may allocate.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace flipnet::linux_port::testing {

class PeerProcess {
 public:
  PeerProcess() = default;
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;
  ~PeerProcess() { stop(); }

  // Starts argv (PATH searched) with stdout and stderr into a pipe; false if it cannot start.
  bool start(const std::vector<std::string>& argv);
  // Reads output until `text` appears in it or timeout_ms passes; true when it appeared.
  bool wait_for_output(const std::string& text, int timeout_ms);
  // Waits up to timeout_ms for the exit, reading output meanwhile; the exit status, or -1 after
  // a timeout (the process is then stopped).
  int wait_for_exit(int timeout_ms);
  // True once the process has ended (reaped without waiting; output read meanwhile).
  bool has_exited();
  // SIGTERM, then SIGKILL if it is still there after a second; reads what is left.
  void stop();

  const std::string& output() const { return output_; }
  bool running() const { return pid_ > 0; }

 private:
  enum class Read { kSome, kNothing, kEnd };
  Read read_some(int timeout_ms);
  void read_rest();  // what is already written, or arrives within 100 ms of the last read

  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string output_;
};

// Runs argv to the end (at most timeout_ms); returns the exit status (-1 on timeout or failure to
// start) and appends its output to *output when given.
int run_peer(const std::vector<std::string>& argv, int timeout_ms, std::string* output = nullptr);

}  // namespace flipnet::linux_port::testing
