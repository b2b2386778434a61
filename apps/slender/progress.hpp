#pragma once
// Progress of a long computation on stderr: the stage, steps done of the total, the time taken and
// an estimate of the time left. Shown when stderr is a terminal or with --progress, never with
// --quiet; on a terminal one line rewritten in place, otherwise a line a second. Used by every
// command that can take more than a couple of seconds (navigate, mission).
#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

namespace slender::cli {

struct ProgressOptions {
  bool progress = false;  ///< --progress: also when stderr is not a terminal
  bool quiet = false;     ///< --quiet: never
};
void add_progress_options(CLI::App& app, ProgressOptions& options);

class Progress {
 public:
  Progress(std::ostream& err, const ProgressOptions& options);
  bool is_enabled() const { return enabled_; }
  /// Starts a stage ("insertion"); its clock starts now. `unit`: what is counted ("steps").
  void start(std::string stage, std::string unit = "steps");
  /// `done` of `total` (1-based: done = total is the last); prints at most every few tenths of a second.
  void update(int done, int total);
  /// Ends the stage with a last line: what was done and how long it took.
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

}  // namespace slender::cli
