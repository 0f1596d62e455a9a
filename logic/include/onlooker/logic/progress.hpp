// The one progress bar of the command-line tools: a line on standard error, redrawn as work
// advances, drawn only on a terminal (a log file or a pipe gets no carriage returns).
#pragma once

#include <cstddef>
#include <string>

namespace onlooker::logic {

class ProgressBar {
 public:
  /// `label` starts the line ("segmenting", "rendering"). The bar is drawn only when
  /// `wanted` and standard error is a terminal.
  ProgressBar(std::string label, bool wanted);
  bool shown() const { return on_; }
  /// `done` of `total` finished. Redraws only when the whole percentage changes or at the
  /// end (the end also ends the line), so a long run writes about a hundred lines' worth.
  void update(size_t done, size_t total);
  /// Erases the bar's line, so a warning printed next starts at the line's beginning.
  void clear_line() const;

 private:
  std::string label_;
  bool on_;
  int last_percent_ = -1;
  bool ended_ = false;
};

}  // namespace onlooker::logic
