// Checked navigation of a parsed JSON document: every access names its JSON path, and a
// value of the wrong kind, or a missing member, throws ObsError "FILE: error: PATH: ...".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "onlooker/obs/error.hpp"

namespace onlooker::obs::detail {

/// One value of a document with its file name and JSON path (`board.x_places[2].number`).
class Node {
 public:
  Node(const nlohmann::ordered_json& value, const std::string& file, std::string path)
      : v_(&value), file_(&file), path_(std::move(path)) {}

  /// The member `key` of this object; missing (or this not an object) is an error.
  Node at(const char* key) const;
  /// The member `key` when present (this must be an object).
  std::optional<Node> find(const char* key) const;
  /// The elements of this array.
  std::vector<Node> items() const;
  /// The member names and values of this object, in the document's order.
  std::vector<std::pair<std::string, Node>> members() const;

  int64_t integer() const;
  double number() const;  // an integer or a float
  std::string string() const;
  bool boolean() const;
  bool is_null() const { return v_->is_null(); }
  bool is_array() const { return v_->is_array(); }
  const nlohmann::ordered_json& json() const { return *v_; }
  const std::string& path() const { return path_; }

  std::vector<std::string> strings() const;     // an array of strings
  std::vector<double> numbers() const;          // an array of numbers
  std::vector<int64_t> integers() const;        // an array of integers

  /// Throws ObsError: "FILE: error: PATH: expected WHAT, found KIND".
  [[noreturn]] void expected(const std::string& what) const;
  /// Throws ObsError: "FILE: error: PATH: MESSAGE".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  const nlohmann::ordered_json* v_;
  const std::string* file_;
  std::string path_;
};

/// Parses `text` as JSON of any shape. A syntax error throws ObsError
/// "FILE:LINE:COL: error: not JSON (WHY)".
nlohmann::ordered_json parse_json(const std::string& text, const std::string& file);

/// Parses `text` as a document of `format`, version `version`: an object whose "format" is
/// that string and whose "version" is that integer. A syntax error, another format or
/// another version throws ObsError naming the file.
nlohmann::ordered_json parse_document(const std::string& text, const std::string& file,
                              const char* format, int version);

}  // namespace onlooker::obs::detail
