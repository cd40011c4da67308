// `glidekit simulate` shows its progress on stderr when stderr is a terminal, and only then
// (a pipe or a file gets the summary alone). The terminal is a pseudo-terminal from forkpty.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "cli_runner.hpp"

namespace glidekit {
namespace {

// Two cycles of the default run: the first progress report is printed at once, later ones
// every 0.5 s.
const char* kRun = "simulate --cycles 2";

struct PtyResult {
  int exit_code = -1;
  std::string terminal;  // everything the child wrote to its terminal (stdout and stderr)
};

PtyResult run_on_terminal(const char* args) {
  PtyResult r;
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) return r;
  if (pid == 0) {
    const std::string cmd = std::string("'") + GLIDEKIT_BINARY + "' " + args;
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) {
      r.terminal.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EOF, or EIO once the child has closed its side (Linux)
    }
  }
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(SimulateProgress, ShownOnATerminal) {
  const PtyResult r = run_on_terminal(kRun);
  ASSERT_EQ(r.exit_code, 0) << r.terminal;
  EXPECT_NE(r.terminal.find("\rsimulate: t = "), std::string::npos) << r.terminal;
  EXPECT_NE(r.terminal.find(" cycles"), std::string::npos);
  // The line is cleared before the summary is printed.
  const auto summary = r.terminal.find("glidekit simulate: east-sea-60kg");
  ASSERT_NE(summary, std::string::npos) << r.terminal;
  EXPECT_LT(r.terminal.rfind("\rsimulate: t = "), summary);
}

TEST(SimulateProgress, NotShownOnAPipe) {
  const testing::CliResult r = testing::run_glidekit(kRun);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("simulate: t ="), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("simulate: t ="), std::string::npos);
  EXPECT_NE(r.out.find("endurance"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace glidekit
