// The tools' output files (tools/common/temporary_file.h, streamed_output.h, file_io.h): a
// temporary of a fresh name beside the output, never an existing file or link; gone after a
// failure and after SIGINT, SIGTERM or SIGHUP; an existing output replaced only with force.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/common/file_io.h"
#include "tools/common/streamed_output.h"
#include "tools/common/temporary_file.h"
#include "tools/common/tool_error.h"

namespace fs = std::filesystem;
using flipnet::tools::StreamedOutput;
using flipnet::tools::TemporaryFile;
using flipnet::tools::ToolError;

namespace {

// A fresh folder per test case, under the build's temporary directory.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("flipnet-file-io-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs `body` in a child process and returns its wait status; `body` may end the child by a
// signal. The temporary's path comes back through a pipe.
template <typename Body>
int in_child(Body body, std::string* path) {
  int pipe_fds[2];
  REQUIRE(::pipe(pipe_fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(pipe_fds[0]);
    body(pipe_fds[1]);
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  char buffer[4096];
  ssize_t got = 0, n = 0;
  while ((n = ::read(pipe_fds[0], buffer + got, sizeof buffer - static_cast<size_t>(got))) > 0)
    got += n;
  ::close(pipe_fds[0]);
  path->assign(buffer, static_cast<size_t>(got));
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  return status;
}

void send_path(int fd, const std::string& path) {
  if (::write(fd, path.data(), path.size()) != static_cast<ssize_t>(path.size())) ::_exit(3);
  ::close(fd);
}

volatile sig_atomic_t g_program_handler_ran = 0;
extern "C" void program_handler(int) {
  g_program_handler_ran = 1;
}

}  // namespace

TEST_CASE("a temporary file is new, beside the output, and gone unless committed", "[file_io]") {
  const fs::path dir = fresh_folder("temporary");
  const std::string output = (dir / "out.csv").string();
  std::string first, second;
  {
    TemporaryFile a(output);
    TemporaryFile b(output);
    first = a.path();
    second = b.path();
    CHECK(first != second);
    CHECK(first.rfind(output + ".tmp-", 0) == 0);
    struct stat st {};
    REQUIRE(::lstat(first.c_str(), &st) == 0);
    CHECK(S_ISREG(st.st_mode));
    CHECK((st.st_mode & 0777) == 0600);  // nobody else reads a half-written output
    a.write("abc", 3);
  }
  CHECK(names_in(dir).empty());
}

TEST_CASE("a ninth temporary file open at once is refused and leaves no file", "[file_io]") {
  const fs::path dir = fresh_folder("many");
  {
    std::vector<std::unique_ptr<TemporaryFile>> open;
    for (int i = 0; i < 8; ++i)
      open.push_back(std::make_unique<TemporaryFile>((dir / ("out" + std::to_string(i))).string()));
    CHECK_THROWS_WITH(TemporaryFile((dir / "ninth").string()),
                      Catch::Matchers::Contains(
                          "ninth: temporary files open at once: more than 8; the limit is 8"));
    CHECK(names_in(dir).size() == 8);
  }
  CHECK(names_in(dir).empty());
  TemporaryFile again((dir / "again").string());  // the slots are free again
  CHECK(names_in(dir).size() == 1);
}

TEST_CASE("write_file_atomically replaces an output only with force and leaves nothing else",
          "[file_io]") {
  const fs::path dir = fresh_folder("atomic");
  const fs::path output = dir / "model.flip";
  flipnet::tools::write_file_atomically(output.string(), std::string("one"), false);
  CHECK(read_text(output) == "one");
  CHECK_THROWS_WITH(
      flipnet::tools::write_file_atomically(output.string(), std::string("two"), false),
      Catch::Matchers::Contains("already exists; pass --force"));
  CHECK(read_text(output) == "one");
  flipnet::tools::write_file_atomically(output.string(), std::string("three"), true);
  CHECK(read_text(output) == "three");
  struct stat st {};
  REQUIRE(::stat(output.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0644);
  CHECK(names_in(dir) == std::set<std::string>{"model.flip"});
}

TEST_CASE("a streamed output appears only at commit, and a failed one leaves no file",
          "[file_io]") {
  const fs::path dir = fresh_folder("streamed");
  const fs::path output = dir / "actions.csv";
  {
    StreamedOutput out(output.string(), false);
    out.stream() << "1,2\n";
    CHECK(!fs::exists(output));
    CHECK(names_in(dir).size() == 1);  // the temporary
    out.commit();
  }
  CHECK(read_text(output) == "1,2\n");
  CHECK_THROWS_WITH(StreamedOutput(output.string(), false),
                    Catch::Matchers::Contains("already exists; pass --force"));
  {
    StreamedOutput out(output.string(), true);
    out.stream() << "3,4\n";
    // Destroyed without commit, as when the run fails: the old output stays, nothing is added.
  }
  CHECK(read_text(output) == "1,2\n");
  CHECK(names_in(dir) == std::set<std::string>{"actions.csv"});
}

TEST_CASE("a streamed output commits to a file created meanwhile only with force", "[file_io]") {
  const fs::path dir = fresh_folder("raced");
  const fs::path output = dir / "actions.csv";
  StreamedOutput out(output.string(), false);
  out.stream() << "1,2\n";
  write_text(output, "someone else's");
  CHECK_THROWS_WITH(out.commit(), Catch::Matchers::Contains("already exists"));
  CHECK(read_text(output) == "someone else's");
}

TEST_CASE("a streamed output to a device writes it in place", "[file_io]") {
  StreamedOutput out("/dev/null", false);
  out.stream() << "1,2\n";
  out.commit();
  struct stat st {};
  REQUIRE(::stat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
}

TEST_CASE("SIGINT, SIGTERM and SIGHUP remove a live temporary and end the program as before",
          "[file_io]") {
  const fs::path dir = fresh_folder("signals");
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    CAPTURE(signal_number);
    std::string path;
    const int status = in_child(
        [&](int fd) {
          ::signal(signal_number, SIG_DFL);
          TemporaryFile temporary((dir / "out.csv").string());
          send_path(fd, temporary.path());
          ::raise(signal_number);
          ::_exit(4);  // not reached: the default action ends the program
        },
        &path);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == signal_number);
    CHECK(path.rfind((dir / "out.csv.tmp-").string(), 0) == 0);
    CHECK(!fs::exists(path));
  }
  CHECK(names_in(dir).empty());
}

TEST_CASE("a temporary leaves an ignored signal ignored and calls the program's own handler",
          "[file_io]") {
  const fs::path dir = fresh_folder("handlers");
  std::string path;
  // nohup: SIGHUP ignored, so the run goes on and the temporary with it until it is dropped.
  int status = in_child(
      [&](int fd) {
        ::signal(SIGHUP, SIG_IGN);
        TemporaryFile temporary((dir / "out.csv").string());
        ::raise(SIGHUP);
        send_path(fd, fs::exists(temporary.path()) ? "kept" : "removed");
      },
      &path);
  CHECK(WIFEXITED(status));
  CHECK(path == "kept");
  // A handler of the program's own (flipnet-ecu's stop flag) runs after the removal, and is the
  // handler again once no temporary is live.
  status = in_child(
      [&](int fd) {
        ::signal(SIGTERM, program_handler);
        std::string result;
        {
          TemporaryFile temporary((dir / "out.csv").string());
          ::raise(SIGTERM);
          result = fs::exists(temporary.path()) ? "kept" : "removed";
        }
        result += g_program_handler_ran ? ",handler ran" : ",handler not run";
        struct sigaction now {};
        ::sigaction(SIGTERM, nullptr, &now);
        result += now.sa_handler == program_handler ? ",restored" : ",not restored";
        send_path(fd, result);
      },
      &path);
  CHECK(WIFEXITED(status));
  CHECK(path == "removed,handler ran,restored");
  CHECK(names_in(dir).empty());
}
