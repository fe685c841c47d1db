#include "capsize/core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

namespace capsize {

std::string ProgressOptions::validate() const {
  if (!(delay_s >= 0.0)) return "delay_s must be >= 0";
  if (!(bar_interval_s >= 0.0)) return "bar_interval_s must be >= 0";
  if (!(line_interval_s >= 0.0)) return "line_interval_s must be >= 0";
  if (bar_width < 5 || bar_width > 200) return "bar_width must be between 5 and 200";
  return {};
}

std::string ProgressReporter::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

ProgressReporter::ProgressReporter(std::string label, std::size_t total, ProgressOptions options, std::ostream* out,
                                   Clock clock)
    : label_(std::move(label)), total_(total), options_(options), out_(out ? out : &std::cerr), clock_(std::move(clock)) {
  if (!clock_) {
    clock_ = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
  }
  start_ = clock_();
  using Mode = ProgressOptions::Mode;
  if (options_.mode == Mode::automatic) {
    bar_ = out_ == &std::cerr && ::isatty(STDERR_FILENO) == 1;
  } else {
    bar_ = options_.mode == Mode::bar;
  }
}

ProgressReporter::~ProgressReporter() {
  try {
    finish();
  } catch (...) {  // never throw from a destructor; progress output is best effort
  }
}

void ProgressReporter::update(std::size_t done) {
  std::lock_guard lock(mutex_);
  advance(done);
}

void ProgressReporter::tick() {
  std::lock_guard lock(mutex_);
  advance(done_ + 1);
}

void ProgressReporter::advance(std::size_t done) {
  if (finished_ || done <= done_) return;
  done_ = std::min(done, total_);
  const double now = clock_();
  const double interval = bar_ ? options_.bar_interval_s : options_.line_interval_s;
  if (now - start_ >= options_.delay_s && now - last_draw_ >= interval && done_ < total_) {
    last_draw_ = now;
    draw(false);
  }
}

void ProgressReporter::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (shown_) draw(true);
}

ProgressCallback ProgressReporter::callback() {
  return [this](std::size_t done, std::size_t total) {
    std::lock_guard lock(mutex_);
    if (total > 0) total_ = total;
    advance(done);
  };
}

void ProgressReporter::draw(bool final_line) {
  if (options_.mode == ProgressOptions::Mode::quiet) return;
  shown_ = true;
  const double elapsed = clock_() - start_;
  const double fraction = total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  const double eta = done_ == 0 ? -1.0 : elapsed * (1.0 - fraction) / fraction;
  const int percent = static_cast<int>(std::floor(100.0 * fraction));
  std::ostream& os = *out_;
  if (bar_) {
    const int filled = static_cast<int>(std::lround(fraction * options_.bar_width));
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                            std::string(static_cast<std::size_t>(options_.bar_width - filled), '.');
    if (final_line) {
      os << fmt::format("\r{} [{}] {:3}%  {}/{}  {} elapsed\x1b[K\n", label_, bar, percent, done_, total_, format_duration(elapsed));
    } else {
      os << fmt::format("\r{} [{}] {:3}%  {}/{}  {} elapsed, ETA {}\x1b[K", label_, bar, percent, done_, total_,
                        format_duration(elapsed), format_duration(eta));
    }
  } else if (final_line) {
    os << fmt::format("capsize: {}: {} of {} done in {}\n", label_, done_, total_, format_duration(elapsed));
  } else {
    os << fmt::format("capsize: {}: {}% ({}/{}), {} elapsed, ETA {}\n", label_, percent, done_, total_,
                      format_duration(elapsed), format_duration(eta));
  }
  os.flush();
}

ProgressFactory stderr_progress(ProgressOptions options) {
  auto current = std::make_shared<std::unique_ptr<ProgressReporter>>();
  return [options, current](const std::string& label) {
    current->reset();  // finishes the previous task's reporter
    if (label.empty()) return ProgressCallback{};
    *current = std::make_unique<ProgressReporter>(label, 0, options);
    return (*current)->callback();
  };
}

}  // namespace capsize
