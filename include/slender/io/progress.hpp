#pragma once
/// Progress of a long computation on a stream (the CLI's stderr): the stage, steps done of the
/// total, the time taken and an estimate of the time left. Shown when stderr is a terminal or when
/// asked for, never when told to be quiet; on a terminal one line rewritten in place, otherwise a
/// line a second. The CLI's navigate and mission use it; the library's own progress callbacks
/// (InsertionOptions::progress, ...) feed it through step_callback().
#include <chrono>
#include <functional>
#include <iosfwd>
#include <string>

namespace slender::io {

/// When progress is shown.
struct ProgressOptions {
  bool progress = false;  ///< also when stderr is not a terminal (the CLI's --progress)
  bool quiet = false;     ///< never (the CLI's --quiet)
};

class Progress {
 public:
  /// Writes to `err`; whether stderr is a terminal decides the form and, without an option, whether.
  Progress(std::ostream& err, const ProgressOptions& options);
  bool is_enabled() const { return enabled_; }
  /// Starts a stage ("insertion"); its clock starts now. `unit`: what is counted ("steps").
  void start(std::string stage, std::string unit = "steps");
  /// `done` of `total` (1-based: done = total is the last); prints at most every few tenths of a second.
  void update(int done, int total);
  /// Ends the stage with a last line: what was done and how long it took [s].
  void finish();
  /// update() as a callback for the library's progress (step index k from 0, count): done = k + 1.
  std::function<void(int, int)> step_callback();

 private:
  std::string line(double elapsed, bool estimate) const;
  std::ostream& err_;
  bool enabled_ = false;
  bool terminal_ = false;
  std::string stage_, unit_;
  int done_ = 0, total_ = 0;
  std::chrono::steady_clock::time_point start_, last_print_;
  bool printed_ = false;
};

}  // namespace slender::io
