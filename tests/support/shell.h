// Tests that run programs: a shell command's exit status and combined output.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace agewalk::test {

struct ShellRun {
  int code = -1;           // exit status; -1 when the program did not exit normally
  bool signalled = false;  // killed by a signal
  std::string out;         // stdout and stderr
};

inline ShellRun shell(const std::string& command) {
  ShellRun r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.signalled = WIFSIGNALED(status);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// agewalk-cli with arguments.
inline ShellRun cli(const std::string& args) { return shell(std::string(AGEWALK_CLI) + " " + args); }

}  // namespace agewalk::test
