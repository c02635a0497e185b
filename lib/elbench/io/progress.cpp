#include "elbench/io/progress.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <unistd.h>

namespace elbench::io {
namespace {

constexpr double kLiveInterval = 0.1, kLineInterval = 5.0;  // s

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ProgressStyle progress_style(bool silenced) {
  if (silenced) return ProgressStyle::off;
  const char* env = std::getenv("ELBENCH_PROGRESS");
  const std::string value = env ? env : "";
  if (value == "0" || value == "off") return ProgressStyle::off;
  if (value == "live") return ProgressStyle::live;
  if (value == "lines") return ProgressStyle::lines;
  if (!value.empty() && value != "1" && value != "auto") {
    throw std::invalid_argument("ELBENCH_PROGRESS: '" + value + "' is none of 0, off, 1, auto, live, lines");
  }
  return isatty(STDERR_FILENO) ? ProgressStyle::live : ProgressStyle::lines;
}

Progress::Progress(std::string unit, std::size_t total, ProgressStyle style, std::ostream& out,
                   std::function<double()> now)
    : unit_(std::move(unit)), total_(total), style_(style), out_(out), now_(now ? std::move(now) : std::function<double()>(steady_seconds)) {
  start_ = now_();
  if (style_ == ProgressStyle::lines) shown_ = start_;  // the first line after an interval, not at once
}

void Progress::step(std::size_t count, bool replayed) {
  if (style_ == ProgressStyle::off) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  done_ += count;
  if (replayed) replayed_ += count;
  const double t = now_();
  const double interval = style_ == ProgressStyle::live ? kLiveInterval : kLineInterval;
  if (t - shown_ >= interval || (style_ == ProgressStyle::live && done_ == total_)) show(t);
}

void Progress::show(double t) {
  shown_ = t;
  const double elapsed = t - start_;
  // The rate of the work done here: what was read back took no time.
  const double rate = elapsed > 0 ? static_cast<double>(done_ - replayed_) / elapsed : 0.0;
  char eta[32] = "—";
  if (rate > 0) std::snprintf(eta, sizeof eta, "%.0f s", static_cast<double>(total_ > done_ ? total_ - done_ : 0) / rate);
  char line[160];
  std::snprintf(line, sizeof line, "%zu/%zu %s, %.3g %s/s, %.0f s elapsed, ETA %s", done_, total_, unit_.c_str(), rate,
                unit_.c_str(), elapsed, eta);
  if (style_ == ProgressStyle::live) {
    out_ << "\r\033[K" << line << std::flush;  // \033[K clears what a longer line left
    drawn_ = true;
  } else {
    out_ << "progress: " << line << "\n" << std::flush;
  }
}

void Progress::finish() {
  if (style_ == ProgressStyle::off) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) out_ << "\r\033[K" << std::flush;
  drawn_ = false;
}

}  // namespace elbench::io
