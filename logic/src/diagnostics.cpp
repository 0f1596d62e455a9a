// Diagnostic collection and the `file:line:col: error:` display with a caret.
#include "onlooker/logic/diagnostics.hpp"

#include <algorithm>
#include <ostream>

namespace onlooker::logic {

void Diagnostics::error(Location loc, std::string message, std::string source_line) {
  items_.push_back({Severity::Error, std::move(message), std::move(loc), std::move(source_line)});
}

void Diagnostics::warning(Location loc, std::string message, std::string source_line) {
  items_.push_back({Severity::Warning, std::move(message), std::move(loc), std::move(source_line)});
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

size_t Diagnostics::error_count() const {
  return static_cast<size_t>(std::count_if(items_.begin(), items_.end(), [](const Diagnostic& d) {
    return d.severity == Severity::Error;
  }));
}

void Diagnostics::sort() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.loc.file != b.loc.file) return a.loc.file < b.loc.file;
    if (a.loc.line != b.loc.line) return a.loc.line < b.loc.line;
    return a.loc.col < b.loc.col;
  });
}

void Diagnostics::print(std::ostream& out) const {
  for (const Diagnostic& d : items_) out << format_diagnostic(d);
}

std::string format_diagnostic(const Diagnostic& d) {
  std::string s;
  if (!d.loc.file.empty()) s += d.loc.file + ":";
  if (d.loc.line > 0) {
    s += std::to_string(d.loc.line) + ":";
    if (d.loc.col > 0) s += std::to_string(d.loc.col) + ":";
  }
  if (!s.empty()) s += " ";
  switch (d.severity) {
    case Severity::Error: s += "error: "; break;
    case Severity::Warning: s += "warning: "; break;
    case Severity::Note: s += "note: "; break;
  }
  s += d.message;
  s += '\n';
  if (!d.source_line.empty() && d.loc.col > 0) {
    s += "  " + d.source_line + "\n  ";
    // Keep tabs so the caret lines up under the same column in a terminal.
    for (uint32_t i = 1; i < d.loc.col && i - 1 < d.source_line.size(); ++i)
      s += d.source_line[i - 1] == '\t' ? '\t' : ' ';
    s += "^\n";
  }
  return s;
}

}  // namespace onlooker::logic
