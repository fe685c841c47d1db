// Progress of long loops (sweeps over Fr, maps over Fr x course, long simulations).
//
// Library code takes a `ProgressCallback` and calls it as work completes; it never prints.
// The CLI (or any caller) passes `ProgressReporter::callback()`, which draws a bar with an ETA
// on stderr when stderr is a terminal, and otherwise writes a plain line every few seconds
// (logs of batch jobs stay readable):
//   TTY:   broaching map [##########..........]  50%  135/270  0:12 elapsed, ETA 0:12
//   plain: capsize: broaching map: 50% (135/270), 12 s elapsed, ETA 12 s
// The ETA assumes the remaining items take as long on average as the finished ones. Nothing
// is shown for work that finishes within `delay_s` (1 s), so quick runs stay quiet.
// The reporter is thread-safe: parallel loops may call it from several threads.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>

namespace capsize {

/// Called with the number of items done so far and the total (done <= total).
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// Calls `progress` when it is set; for library loops.
inline void report_progress(const ProgressCallback& progress, std::size_t done, std::size_t total) {
  if (progress) progress(done, total);
}

struct ProgressOptions {
  enum class Mode { automatic, bar, lines, quiet };
  Mode mode = Mode::automatic;  ///< automatic: bar when the stream is stderr and a TTY, else lines
  double delay_s = 1.0;         ///< nothing is shown before this much time has passed [s]
  double bar_interval_s = 0.1;  ///< least time between bar redraws [s]
  double line_interval_s = 5.0; ///< least time between plain lines [s]
  int bar_width = 30;           ///< characters of the bar
  std::string validate() const;
};

/// Makes one progress callback per labelled task (e.g. per analysis of a study or per map).
/// Called with an empty label it ends the current task and returns an empty callback: callers
/// do so when a task is over, so that its final line comes before whatever they print next.
using ProgressFactory = std::function<ProgressCallback(const std::string& label)>;

class ProgressReporter;
/// Reporters on std::cerr, one per task; a task's reporter finishes when the factory is called
/// with an empty label, when the next task starts, or when the last copy of the factory is
/// destroyed.
ProgressFactory stderr_progress(ProgressOptions options = {});

class ProgressReporter {
 public:
  using Clock = std::function<double()>;  ///< seconds since an arbitrary origin

  /// Reports to `out` (std::cerr when null). `clock` replaces the steady clock (for tests).
  ProgressReporter(std::string label, std::size_t total, ProgressOptions options = {}, std::ostream* out = nullptr,
                   Clock clock = {});
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// Sets the number of items done (a smaller number than before is ignored).
  void update(std::size_t done);
  /// One more item done.
  void tick();
  /// Final line (or bar at 100 % and a newline) with the elapsed time, when anything was shown
  /// before; called by the destructor when not called before.
  void finish();
  /// A callback for library loops; `total` passed to it replaces the reporter's total.
  ProgressCallback callback();

  bool uses_bar() const { return bar_; }
  std::size_t done() const { return done_; }

  /// "0:12", "1:02:03" (h:mm:ss when an hour or more).
  static std::string format_duration(double seconds);

 private:
  void advance(std::size_t done);  // with the mutex held
  void draw(bool final_line);
  std::string label_;
  std::size_t total_;
  std::size_t done_ = 0;
  ProgressOptions options_;
  std::ostream* out_;
  Clock clock_;
  double start_ = 0.0;
  double last_draw_ = -1e300;
  bool bar_ = false;
  bool finished_ = false;
  bool shown_ = false;
  std::mutex mutex_;
};

}  // namespace capsize
