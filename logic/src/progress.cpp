// The progress bar (onlooker/logic/progress.hpp).
#include "onlooker/logic/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace onlooker::logic {

ProgressBar::ProgressBar(std::string label, bool wanted)
    : label_(std::move(label)), on_(wanted && ::isatty(2)) {}

void ProgressBar::update(size_t done, size_t total) {
  if (!on_ || ended_) return;
  total = std::max<size_t>(1, total);
  done = std::min(done, total);
  const int percent = static_cast<int>(100 * done / total);
  if (percent == last_percent_ && done != total) return;
  last_percent_ = percent;
  constexpr int width = 40;
  const int filled = static_cast<int>(width * done / total);
  std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu", label_.c_str(), filled,
               "########################################", width - filled, "", done, total);
  if (done == total) {
    std::fprintf(stderr, "\n");
    ended_ = true;
  }
  std::fflush(stderr);
}

void ProgressBar::clear_line() const {
  if (on_) std::fprintf(stderr, "\r\033[K");
}

}  // namespace onlooker::logic
