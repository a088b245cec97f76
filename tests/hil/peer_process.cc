#include "tests/hil/peer_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

extern char** environ;

namespace flipnet::linux_port::testing {

namespace {

long long now_ms() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1000LL + t.tv_nsec / 1000000;
}

}  // namespace

bool PeerProcess::start(const std::vector<std::string>& argv) {
  stop();
  output_.clear();
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return false;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int failed = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (failed != 0) {
    pid_ = -1;
    ::close(fds[0]);
    return false;
  }
  out_fd_ = fds[0];
  return true;
}

PeerProcess::Read PeerProcess::read_some(int timeout_ms) {
  if (out_fd_ < 0) return Read::kEnd;
  pollfd p{out_fd_, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0) return Read::kNothing;  // nothing yet, or EINTR
  char buffer[4096];
  const ssize_t got = ::read(out_fd_, buffer, sizeof buffer);
  if (got > 0) {
    output_.append(buffer, static_cast<size_t>(got));
    return Read::kSome;
  }
  if (got < 0 && errno == EINTR) return Read::kNothing;
  ::close(out_fd_);
  out_fd_ = -1;
  return Read::kEnd;
}

void PeerProcess::read_rest() {
  while (read_some(100) == Read::kSome) {
  }
}

bool PeerProcess::wait_for_output(const std::string& text, int timeout_ms) {
  const long long deadline = now_ms() + timeout_ms;
  while (output_.find(text) == std::string::npos) {
    const long long left = deadline - now_ms();
    if (left <= 0 || read_some(static_cast<int>(left < 50 ? left : 50)) == Read::kEnd) {
      return output_.find(text) != std::string::npos;
    }
  }
  return true;
}

int PeerProcess::wait_for_exit(int timeout_ms) {
  const long long deadline = now_ms() + timeout_ms;
  while (pid_ > 0) {
    int status = 0;
    const pid_t done = waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      pid_ = -1;
      read_rest();
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (now_ms() >= deadline) {
      stop();
      return -1;
    }
    read_some(20);
  }
  return -1;
}

bool PeerProcess::has_exited() {
  if (pid_ <= 0) return true;
  read_some(0);
  if (waitpid(pid_, nullptr, WNOHANG) != pid_) return false;
  pid_ = -1;
  read_rest();
  return true;
}

void PeerProcess::stop() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      read_some(10);
    }
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
  }
  read_rest();
  if (out_fd_ >= 0) ::close(out_fd_);
  out_fd_ = -1;
}

int run_peer(const std::vector<std::string>& argv, int timeout_ms, std::string* output) {
  PeerProcess peer;
  if (!peer.start(argv)) return -1;
  const int status = peer.wait_for_exit(timeout_ms);
  if (output != nullptr) *output += peer.output();
  return status;
}

}  // namespace flipnet::linux_port::testing
