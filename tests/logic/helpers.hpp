// Helpers the logic unit tests share: consulting a text into an engine, running a goal and
// reading its answers as writeq text, and writing temporary input files.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/writer.hpp"

namespace onlooker::logic::test {

/// Consults `text` into `e` under the file name `name`; fails the test with the
/// diagnostics if it had errors.
inline void load(Engine& e, std::string_view text, const std::string& name = "test.pl") {
  Diagnostics d;
  bool ok = e.consult_string(text, name, d);
  std::ostringstream msg;
  d.print(msg);
  INFO(msg.str());
  REQUIRE(ok);
}

/// The writeq text of a term.
inline std::string text_of(const ast::OwnedTerm& t, Engine& e) {
  WriteOptions w;
  w.quoted = true;
  return term_to_string(t.arena, t.root, e.program().ops(), w);
}

/// The writeq text of `var` in the first solution of `goal`; "<fail>" when there is none,
/// "<error: TEXT>" when it raised.
inline std::string first(Engine& e, std::string_view goal, std::string_view var,
                         const Limits& lim = {}) {
  Query q = e.query(goal, lim);
  if (q.next()) return text_of(q.value(var), e);
  if (q.outcome() == Outcome::Error) return "<error: " + q.error_text() + ">";
  return "<fail>";
}

/// The writeq texts of `var` over all solutions of `goal`, comma-separated, then
/// "<error: TEXT>" if it raised.
inline std::string all(Engine& e, std::string_view goal, std::string_view var) {
  Query q = e.query(goal);
  std::string out;
  while (q.next()) out += (out.empty() ? "" : ",") + text_of(q.value(var), e);
  if (q.outcome() == Outcome::Error) out += "<error: " + q.error_text() + ">";
  return out;
}

/// The first `max_solutions` solutions of `goal` under a limit of `inferences`, each as
/// "{T1;T2;...;}" of the writeq texts of `vars`, then "<error: TEXT>" if it raised: the
/// answers two engines must agree on in the differential tests.
inline std::string solutions_text(Engine& e, std::string_view goal,
                                  std::initializer_list<std::string_view> vars,
                                  uint64_t inferences, int max_solutions) {
  Limits lim;
  lim.inferences = inferences;
  Query q = e.query(goal, lim);
  std::string out;
  for (int n = 0; n < max_solutions && q.next(); ++n) {
    out += "{";
    for (std::string_view v : vars) out += text_of(q.value(v), e) + ";";
    out += "}";
  }
  if (q.outcome() == Outcome::Error) out += "<error: " + q.error_text() + ">";
  return out;
}

/// True when `goal` has a solution; an error fails the check.
inline bool holds(Engine& e, std::string_view goal) {
  Query q = e.query(goal);
  bool ok = q.next();
  INFO(goal << " -> " << (q.outcome() == Outcome::Error ? q.error_text() : std::string()));
  CHECK(q.outcome() != Outcome::Error);
  return ok;
}

/// "true", "false" or "<error: TEXT>" for the first solution of `goal`.
inline std::string run(Engine& e, std::string_view goal, const Limits& lim = {}) {
  Query q = e.query(goal, lim);
  if (q.next()) return "true";
  if (q.outcome() == Outcome::Error) return "<error: " + q.error_text() + ">";
  return "false";
}

/// The formal part E of the error(E, _) that `goal` raises, caught by catch/3 in Prolog
/// ("none" when it raises nothing).
inline std::string iso_error(Engine& e, const std::string& goal) {
  return first(e, "catch((" + goal + "), error(E, _), true), (var(E) -> E = none ; true)", "E");
}

/// Writes `text` to `name` in the folder `folder` of the temporary directory (created if
/// needed) and returns the file's path.
inline std::string temp_file(const std::string& folder, const std::string& name,
                             const std::string& text) {
  auto dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace onlooker::logic::test
