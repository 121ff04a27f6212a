#pragma once
#include <functional>
// Test helpers for the ROS tests: the Debian interpreter and tools, child processes that are
// always cleaned up, and a free loopback port.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

/// Skips a case that runs the `ghostlab` binary in a build that has none: the fuzz preset
/// builds the core and io suites under ASan without the app (the asan preset builds the app
/// under ASan too, and the normal build runs these cases).
#define GHOSTLAB_REQUIRE_APP()                           \
  if (std::string(GHOSTLAB_BINARY).empty()) GTEST_SKIP() \
      << "this build has no ghostlab: the fuzz preset builds none (the normal build and the asan preset run this case)"

namespace ghostlab::test {

/// python3-rosbag and friends live in Debian's interpreter, not in a virtualenv's.
inline std::string debianPython() {
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

inline bool toolExists(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

inline bool pythonHasRosbag() {
  return std::system((debianPython() + " -c 'import rosbag, sensor_msgs.msg' > /dev/null 2>&1").c_str()) == 0;
}

/// Runs a shell command, returns its exit status and (optionally) its output.
inline int runCommand(const std::string& cmd, std::string* output = nullptr) {
  std::string out;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = ::pclose(p);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Something listens on 127.0.0.1:port (a master that came up).
inline bool loopbackPortOpen(int port) {
  int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(std::uint16_t(port));
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

/// A free TCP port on 127.0.0.1 (bound, read, released).
inline int freeLoopbackPort() {
  int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

/// A child process (its own process group) killed and reaped when this goes out of scope.
class ChildProcess {
 public:
  ChildProcess() = default;
  /// argv[0] is looked up in PATH; env entries "K=V" are added to the environment;
  /// stdout and stderr go to `logFile`.
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& env, const std::string& logFile) {
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
      FILE* f = std::fopen(logFile.c_str(), "w");
      if (f) {
        ::dup2(fileno(f), 1);
        ::dup2(fileno(f), 2);
      }
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      std::_Exit(127);
    }
    if (pid_ > 0) ::setpgid(pid_, pid_);
  }
  ChildProcess(ChildProcess&& o) noexcept : pid_(o.pid_) { o.pid_ = -1; }
  ChildProcess& operator=(ChildProcess&& o) noexcept {
    stop();
    pid_ = o.pid_;
    o.pid_ = -1;
    return *this;
  }
  ~ChildProcess() { stop(); }
  bool running() const { return pid_ > 0; }
  /// Waits up to `timeout` for the process to exit; returns its exit status or -1.
  int wait(std::chrono::milliseconds timeout) {
    if (pid_ <= 0) return exitStatus_;
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        exitStatus_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return exitStatus_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  /// SIGINT, then SIGKILL after a grace period; the whole process group.
  void stop() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGINT);
    if (wait(std::chrono::milliseconds(3000)) == -1 && pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
    }
  }

 private:
  pid_t pid_ = -1;
  int exitStatus_ = -1;
};

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Polls `cond` every 50 ms for up to `seconds`; its last answer.
inline bool waitFor(const std::function<bool()>& cond, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (cond()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return cond();
}

}  // namespace ghostlab::test
