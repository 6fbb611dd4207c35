// `ccnbd report --jobs N`: the stages of different specimens in N worker processes at a time.
// Each worker is this program with the same command line plus `--worker SPECIMEN`: it runs every
// method on that specimen into the shared cache and writes nothing else. Processes, not threads:
// the FEM stages use MPI and Trilinos on MPI_COMM_WORLD, which two threads must not share. A
// stage's result depends only on its inputs (cache key), so the report is the same whatever N.
// Registers no command.
#include "ccnbd/pipeline/report_stages.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"

#include <fstream>
#include <iterator>
#include <map>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace ccnbd::pipeline::report_stage
{
namespace
{
// This process's own command line, argv[0] first (Linux: /proc/self/cmdline, NUL-separated).
std::vector<std::string> own_arguments()
{
  std::ifstream     in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::string              cur;
  for (char c : all)
    if (c == '\0')
      args.push_back(cur), cur.clear();
    else
      cur += c;
  if (!cur.empty())
    args.push_back(cur);
  if (args.empty())
    throw std::runtime_error("report --jobs: cannot read /proc/self/cmdline");
  return args;
}

} // namespace

std::vector<std::string> run_report_workers(const std::vector<std::string>& specimens, int jobs)
{
  const auto                   base = own_arguments();
  // this very program, even if its file was replaced (rebuilt) since it started
  const std::string            exe  = "/proc/self/exe";
  std::map<pid_t, std::string> running;
  std::vector<std::string>     failed;
  auto                         wait_one = [&]
  {
    int         status = 0;
    const pid_t pid    = waitpid(-1, &status, 0);
    if (pid <= 0)
      throw std::runtime_error("report --jobs: waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end())
      return; // not a worker
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    log::info("report: worker " + it->second +
              (ok ? " done"
                  : " FAILED (exit status " +
                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"));
    if (!ok)
      failed.push_back(it->second);
    running.erase(it);
  };
  for (const auto& name : specimens)
  {
    while (static_cast<int>(running.size()) >= jobs)
      wait_one();
    std::vector<std::string> args = base;
    args.push_back("--worker");
    args.push_back(name);
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("report --jobs: cannot start a worker for " + name);
    log::info("report: worker " + name + " started (pid " + std::to_string(pid) + ")");
    running[pid] = name;
  }
  while (!running.empty())
    wait_one();
  return failed;
}
} // namespace ccnbd::pipeline::report_stage
