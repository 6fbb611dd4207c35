#include "ccnbd/core/log.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <sstream>
#include <unistd.h>

namespace ccnbd::log
{
namespace
{
std::mutex& mutex()
{
  static std::mutex m;
  return m;
}
Sink& sink()
{
  static Sink s;
  return s;
}
bool& quiet_flag()
{
  static bool q = false;
  return q;
}
const char* name(Level l)
{
  switch (l)
  {
    case Level::debug:
      return "debug";
    case Level::info:
      return "info";
    case Level::warning:
      return "warning";
    default:
      return "error";
  }
}
void emit(Level level, const std::string& text)
{
  if (quiet_flag() && (level == Level::info || level == Level::debug))
    return;
  if (level == Level::debug && !std::getenv("CCNBD_DEBUG"))
    return;
  std::lock_guard<std::mutex> lock(mutex());
  if (sink())
    sink()(level, text);
  else
    std::cerr << "ccnbd: " << name(level) << ": " << text << "\n";
}
} // namespace

void set_sink(Sink s)
{
  std::lock_guard<std::mutex> lock(mutex());
  sink() = std::move(s);
}
void set_quiet(bool q) { quiet_flag() = q; }
bool quiet() { return quiet_flag(); }
bool progress_enabled()
{
  const char* ci = std::getenv("CI");
  return !quiet_flag() && isatty(fileno(stderr)) && !(ci && *ci);
}

void debug(const std::string& t) { emit(Level::debug, t); }
void info(const std::string& t) { emit(Level::info, t); }
void warning(const std::string& t) { emit(Level::warning, t); }
void error(const std::string& t) { emit(Level::error, t); }

Progress::Progress(std::string label, long total)
  : label_(std::move(label)), total_(total), start_(std::chrono::steady_clock::now()),
    last_(start_)
{
}

Progress::~Progress() { finish(); }

std::string Progress::line(const std::string& label, long step, long total, double elapsed_s)
{
  std::ostringstream os;
  os.precision(3);
  const double frac = total > 0 ? double(step) / double(total) : 0.0;
  const double rate = elapsed_s > 0 ? step / elapsed_s : 0.0;
  os << label << ": step " << step << "/" << total << " (" << std::fixed;
  os.precision(1);
  os << 100.0 * frac << " %), " << std::scientific;
  os.precision(2);
  os << rate << " steps/s, ETA ";
  if (rate > 0 && step < total)
  {
    const long eta = static_cast<long>((total - step) / rate + 0.5);
    if (eta >= 3600)
      os << eta / 3600 << " h " << (eta % 3600) / 60 << " min";
    else if (eta >= 60)
      os << eta / 60 << " min " << eta % 60 << " s";
    else
      os << eta << " s";
  }
  else
    os << (step >= total ? "0 s" : "?");
  return os.str();
}

void Progress::update(long step)
{
  if (!progress_enabled())
    return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && std::chrono::duration<double>(now - last_).count() < 0.5 && step < total_)
    return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::lock_guard<std::mutex> lock(mutex());
  std::cerr << "\r\033[K" << line(label_, step, total_, elapsed) << std::flush;
  drawn_ = true;
}

void Progress::finish()
{
  if (finished_)
    return;
  finished_ = true;
  if (drawn_)
  {
    std::lock_guard<std::mutex> lock(mutex());
    std::cerr << "\n";
  }
}
} // namespace ccnbd::log
