// Diagnostics are data: every user-facing error is collected as a Diagnostic with a
// location and printed as `file:line:col: error: message`, the source line and a caret.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace onlooker::logic {

enum class Severity { Error, Warning, Note };

struct Location {
  std::string file;    // empty for text that came from no file
  uint32_t line = 0;   // 1-based; 0 = unknown
  uint32_t col = 0;    // 1-based; 0 = unknown
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string message;
  Location loc;
  std::string source_line;  // the text of line `loc.line`, for the caret display; may be empty
};

class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void error(Location loc, std::string message, std::string source_line = {});
  void warning(Location loc, std::string message, std::string source_line = {});
  const std::vector<Diagnostic>& all() const { return items_; }
  bool has_errors() const;
  size_t error_count() const;
  bool empty() const { return items_.empty(); }
  void clear() { items_.clear(); }
  /// Sorts by file, line, column (stable), so output is deterministic.
  void sort();
  /// Prints every diagnostic, one block each.
  void print(std::ostream& out) const;

 private:
  std::vector<Diagnostic> items_;
};

/// Formats one diagnostic: "file:line:col: error: msg\n  source line\n      ^\n".
std::string format_diagnostic(const Diagnostic& d);

}  // namespace onlooker::logic
