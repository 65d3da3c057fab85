// Runs a program as a child process for the CLI tests: stdin from a string,
// stdout and stderr captured, in a given working folder, with environment
// entries added to (or replacing) the inherited ones. The streams go through
// files, so a child that writes a lot cannot block on a full pipe.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace noisegen::test {

struct ProcessResult {
  std::string command;  // the command line, for failure messages
  int exitStatus = -1;  // -1 when the child did not exit normally
  int signal = 0;       // the signal that ended it, if one did
  bool timedOut = false;
  std::string out;
  std::string err;
};

struct ProcessOptions {
  std::filesystem::path workDir;  // the child's working folder
  std::filesystem::path ioDir;    // holds the stdin/stdout/stderr files
  std::string stdinText;
  std::vector<std::string> environment;  // "NAME=value"
  std::chrono::seconds timeout{60};
};

inline std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline ProcessResult runProcess(const std::vector<std::string>& argv,
                                const ProcessOptions& options) {
  namespace fs = std::filesystem;
  ProcessResult result;
  for (const std::string& arg : argv) result.command += (result.command.empty() ? "" : " ") + arg;

  const std::string inPath = (options.ioDir / "stdin").string();
  const std::string outPath = (options.ioDir / "stdout").string();
  const std::string errPath = (options.ioDir / "stderr").string();
  const std::string workDir = options.workDir.string();
  {
    std::ofstream in(inPath, std::ios::binary | std::ios::trunc);
    in << options.stdinText;
  }

  // Inherited environment, less the names `options.environment` sets.
  std::vector<std::string> env;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    const std::string name = text.substr(0, text.find('='));
    bool overridden = false;
    for (const std::string& set : options.environment) {
      if (set.substr(0, set.find('=')) == name) overridden = true;
    }
    if (!overridden) env.push_back(text);
  }
  env.insert(env.end(), options.environment.begin(), options.environment.end());

  // Everything the child touches is prepared before fork().
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  std::vector<char*> envp;
  for (const std::string& entry : env) envp.push_back(const_cast<char*>(entry.c_str()));
  envp.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid < 0) return result;
  if (pid == 0) {
    const int in = ::open(inPath.c_str(), O_RDONLY);
    const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(126);
    if (::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0) ::_exit(126);
    ::close(in);
    ::close(out);
    ::close(err);
    if (::chdir(workDir.c_str()) != 0) ::_exit(126);
    ::execve(args[0], args.data(), envp.data());
    ::_exit(127);
  }

  const auto deadline = std::chrono::steady_clock::now() + options.timeout;
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return result;
    if (!result.timedOut && std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      result.timedOut = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFEXITED(status)) result.exitStatus = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.out = readWholeFile(outPath);
  result.err = readWholeFile(errPath);
  fs::remove(inPath);
  return result;
}

}  // namespace noisegen::test
