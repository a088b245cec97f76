#include "tools/common/temporary_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

// A tool writes its outputs one after another, so one temporary is live at a time; the rest is
// room for a tool that keeps two outputs open.
constexpr int kMaxLiveTemporaries = 8;
// 62^12 (about 3e21) names: a clash with an existing file is retried, never opened.
constexpr size_t kRandomNameChars = 12;
constexpr int kCreateAttempts = 100;
// The signals that end a tool run from a terminal or a job control: each removes the temporaries.
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kSignalCount = sizeof kCleanupSignals / sizeof kCleanupSignals[0];

static_assert(std::atomic<const char*>::is_always_lock_free,
              "the signal handler reads the paths without a lock");
// The paths the handler removes, each saved before the work that writes the file.
std::atomic<const char*> g_live[kMaxLiveTemporaries];
std::mutex g_mutex;  // guards the fields below; the handler reads them only while they are set
int g_live_count = 0;
struct sigaction g_previous[kSignalCount];
bool g_replaced[kSignalCount] = {};

extern "C" void remove_live_temporaries(int signal_number) {
  for (auto& slot : g_live) {
    const char* path = slot.exchange(nullptr);
    if (path != nullptr) ::unlink(path);
  }
  // Then what the program had: by default it ends by the signal, as if no handler had run.
  for (int i = 0; i < kSignalCount; ++i) {
    if (kCleanupSignals[i] == signal_number) ::sigaction(signal_number, &g_previous[i], nullptr);
  }
  ::raise(signal_number);
}

// The cleanup signals held back while a path is saved or dropped: neither a file without its
// saved path nor a saved path without its file (which could be someone else's by then).
class CleanupSignalsBlocked {
 public:
  CleanupSignalsBlocked() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kCleanupSignals) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~CleanupSignalsBlocked() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  CleanupSignalsBlocked(const CleanupSignalsBlocked&) = delete;
  CleanupSignalsBlocked& operator=(const CleanupSignalsBlocked&) = delete;

 private:
  sigset_t old_;
};

// With the cleanup signals blocked. A signal the program ignores (nohup) stays ignored.
int save_path(const char* path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  int slot = -1;
  for (int i = 0; i < kMaxLiveTemporaries && slot < 0; ++i) {
    if (g_live[i].load() == nullptr) slot = i;
  }
  if (slot < 0) return -1;
  g_live[slot].store(path);
  if (g_live_count++ == 0) {
    for (int i = 0; i < kSignalCount; ++i) {
      ::sigaction(kCleanupSignals[i], nullptr, &g_previous[i]);
      g_replaced[i] = g_previous[i].sa_handler != SIG_IGN;
      if (!g_replaced[i]) continue;
      struct sigaction action {};
      action.sa_handler = remove_live_temporaries;
      action.sa_flags = SA_RESTART;  // a program handler chained to returns to its reads
      sigemptyset(&action.sa_mask);
      for (int s : kCleanupSignals) sigaddset(&action.sa_mask, s);
      ::sigaction(kCleanupSignals[i], &action, nullptr);
    }
  }
  return slot;
}

// With the cleanup signals blocked: the last path dropped gives the program its handlers back.
void drop_path(int slot) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_live[slot].store(nullptr);
  if (--g_live_count > 0) return;
  for (int i = 0; i < kSignalCount; ++i) {
    if (g_replaced[i]) ::sigaction(kCleanupSignals[i], &g_previous[i], nullptr);
    g_replaced[i] = false;
  }
}

std::string random_name(const std::string& output) {
  static const char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char bytes[kRandomNameChars];
  size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ToolError(output + ": cannot name a temporary file: " + std::strerror(errno));
    got += static_cast<size_t>(n);
  }
  std::string name;
  for (unsigned char b : bytes) name += kChars[b % (sizeof kChars - 1)];
  return name;
}

}  // namespace

TemporaryFile::TemporaryFile(const std::string& output) : output_(output) {
  CleanupSignalsBlocked blocked;
  for (int attempt = 0; attempt < kCreateAttempts && fd_ < 0; ++attempt) {
    std::string candidate = output + ".tmp-" + random_name(output);
    fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd_ >= 0) {
      path_ = std::move(candidate);
    } else if (errno != EEXIST) {
      throw ToolError(output +
                      ": cannot create a temporary file beside it: " + std::strerror(errno));
    }
  }
  if (fd_ < 0)
    throw ToolError(output + ": no free temporary name beside it in " +
                    std::to_string(kCreateAttempts) + " attempts");
  slot_ = save_path(path_.c_str());
  if (slot_ < 0) {
    ::close(fd_);
    ::unlink(path_.c_str());
    throw ToolError(output + ": temporary files open at once: more than " +
                    std::to_string(kMaxLiveTemporaries) + "; the limit is " +
                    std::to_string(kMaxLiveTemporaries));
  }
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (slot_ >= 0) remove();
}

void TemporaryFile::remove() {
  CleanupSignalsBlocked blocked;
  drop_path(slot_);
  slot_ = -1;
  ::unlink(path_.c_str());
}

void TemporaryFile::write(const void* data, size_t size) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ToolError("cannot write " + path_ + ": " + std::strerror(errno));
    bytes += n;
    size -= static_cast<size_t>(n);
  }
}

void TemporaryFile::commit(bool force) {
  if (::fchmod(fd_, 0644) != 0 || ::fsync(fd_) != 0) {
    const int error = errno;
    throw ToolError("cannot write " + path_ + ": " + std::strerror(error));
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int error = errno;
    throw ToolError("cannot write " + path_ + ": " + std::strerror(error));
  }
  CleanupSignalsBlocked blocked;
  if (force) {
    if (::rename(path_.c_str(), output_.c_str()) != 0) {
      const int error = errno;
      throw ToolError("cannot move " + path_ + " to " + output_ + ": " + std::strerror(error));
    }
    drop_path(slot_);
    slot_ = -1;
    return;
  }
  if (::link(path_.c_str(), output_.c_str()) != 0) {
    const int error = errno;
    if (error == EEXIST)
      throw ToolError("output " + output_ + " already exists; pass --force to overwrite it");
    throw ToolError("cannot create " + output_ + ": " + std::strerror(error));
  }
  remove();
}

}  // namespace flipnet::tools
