// The one logging and progress helper. Library code never prints: it reports through here.
// Messages go to stderr; progress lines (step, %, rate, ETA) appear only when stderr is a
// terminal and the run is not quiet (--quiet, or CI=true, or no tty).
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace ccnbd::log
{
enum class Level
{
  debug,
  info,
  warning,
  error
};

/// Where messages go. The default sink writes "ccnbd: <level>: <text>" to stderr.
using Sink = std::function<void(Level, const std::string&)>;

void set_sink(Sink sink); ///< nullptr restores the default
void set_quiet(bool quiet); ///< quiet: info and progress are dropped, warnings still shown
bool quiet();
/// True when progress lines should be drawn: stderr is a tty, not quiet, CI unset.
bool progress_enabled();

void debug(const std::string& text);
void info(const std::string& text);
void warning(const std::string& text);
void error(const std::string& text);

/// Progress of a long loop with a known number of steps:
///   Progress p("dem", n_steps); for (...) p.update(step); p.finish();
/// Draws "dem: step 1200/50000 (2.4 %), 3.1e+03 steps/s, ETA 15 s" at most every 0.5 s.
class Progress
{
public:
  Progress(std::string label, long total);
  ~Progress();
  void update(long step);
  void finish();
  /// The text of the progress line for `step` after `elapsed_s` seconds (tested directly).
  static std::string line(const std::string& label, long step, long total, double elapsed_s);

private:
  std::string                           label_;
  long                                  total_;
  std::chrono::steady_clock::time_point start_, last_;
  bool                                  drawn_ = false, finished_ = false;
};
} // namespace ccnbd::log
