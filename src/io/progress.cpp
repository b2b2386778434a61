#include "slender/io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <ostream>

#include <fmt/format.h>

namespace slender::io {

Progress::Progress(std::ostream& err, const ProgressOptions& options)
    : err_(err), terminal_(isatty(STDERR_FILENO) == 1) {
  enabled_ = !options.quiet && (options.progress || terminal_);
}

void Progress::start(std::string stage, std::string unit) {
  stage_ = std::move(stage);
  unit_ = std::move(unit);
  done_ = total_ = 0;
  printed_ = false;
  start_ = last_print_ = std::chrono::steady_clock::now();
}

std::string Progress::line(double elapsed, bool estimate) const {
  std::string text = fmt::format("slender: {} {}/{} {}, {:.1f} s", stage_, done_, total_, unit_, elapsed);
  if (estimate && done_ > 0 && done_ < total_)
    text += fmt::format(", about {:.0f} s left", elapsed * (total_ - done_) / done_);
  return text;
}

void Progress::update(int done, int total) {
  done_ = std::clamp(done, 0, std::max(total, 0));
  total_ = total;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (terminal_ ? 0.2 : 1.0) || done_ >= total_) return;  // the last one is finish()'s
  last_print_ = now;
  printed_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (terminal_)
    err_ << "\r" << line(elapsed, true) << "\x1b[K" << std::flush;
  else
    err_ << line(elapsed, true) << "\n" << std::flush;
}

void Progress::finish() {
  if (!enabled_ || total_ == 0) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_ && printed_) err_ << "\r";
  err_ << line(elapsed, false) << (terminal_ ? "\x1b[K\n" : "\n") << std::flush;
  total_ = 0;
}

std::function<void(int, int)> Progress::step_callback() {
  return [this](int k, int count) { update(k + 1, count); };
}

}  // namespace slender::io
