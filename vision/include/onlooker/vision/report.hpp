// `vision report`: what was seen and learned as one self-contained HTML page (styles and
// pictures inline, no script, nothing fetched): the recording's timeline, each state's frame
// with its pieces outlined and named, its semantic graph and the board from above, the
// board's discovery (singular values, the error curve of the place count), the learned rules
// with their statistics and examples, a check's precision and recall with the wrong moves
// drawn as boards, a play's solution, and every warning.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "onlooker/vision/frame_source.hpp"

namespace onlooker::vision {

/// What the report is made of; only `obs_dir` is required.
struct ReportOptions {
  std::string obs_dir;           // a `vision extract` output folder (states.json, clauses.json)
  std::string theory_path;       // `ilp learn` output, .pl or --json ("" = none)
  std::string kb_path;           // the shared background (kb/games.pl): with it, the examples
                                 // each rule proves are listed ("" = not)
  std::string recording_dir;     // the recording, for the states' pictures ("" = none)
  SourceOptions source;          // how to open the recording
  std::string check_path;        // `games check --json` output ("" = none)
  std::string play_path;         // `games play --json` output ("" = none)
  uint32_t picture_width = 320;  // pictures wider than this are scaled down by a whole factor
};

/// What a report holds, for the caller to print.
struct ReportSummary {
  size_t states = 0, pictures = 0, rules = 0, warnings = 0;
  size_t bytes = 0;
};

/// The report's HTML text. Throws std::runtime_error naming the file at fault (and its line
/// and column, or JSON path) on unreadable or malformed input.
std::string report_html(const ReportOptions& options, ReportSummary* summary = nullptr);

/// report_html written to `out_path` through a temporary sibling renamed at the end (no
/// half-written report; an earlier report stays until the new one is whole).
ReportSummary write_report(const ReportOptions& options, const std::string& out_path);

/// `text` with & < > " ' replaced by character references: safe in element content and in
/// quoted attribute values.
std::string html_escape(std::string_view text);

/// Standard base64 (RFC 4648, with padding).
std::string base64(std::string_view bytes);

}  // namespace onlooker::vision
