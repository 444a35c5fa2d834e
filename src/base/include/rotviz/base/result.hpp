// rotviz::Result — the value of an operation that can fail on bad input.
//
// Recoverable failures (a non-orthogonal matrix, a zero vector, a malformed number) come back
// as an Error; programmer errors are assertions instead (ROTVIZ_CHECK, rotviz/base/check.hpp,
// where a release build must catch them too). An Error holds what is wrong and, apart from it,
// where: the function that finds the fault says what; each caller that knows where the input
// came from (a flag, a line of a list, a file and the JSON path in it) adds that; the edge (the
// command line, the Python module) formats the one line, message(), once.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace rotviz {

struct Error {
  explicit Error(std::string whatIsWrong) : what(std::move(whatIsWrong)) {}

  // What is wrong, without where ("not a number", "not orthogonal: det = 0.5").
  std::string what;
  // Where the input lies, outermost first, when it is not (only) a file's value: a flag
  // ("--scene"), a line of a list ("list.jsonl:3"), a frame ("frame 4").
  std::vector<std::string> where{};
  // The file the wrong input is in, as given, and in it the JSON path of the value
  // ("objects[2].fit"; empty: the file as a whole), or the line and column at which it stops
  // being JSON (0: not known). An image file that cannot be read or written is named here too,
  // so that a caller can tell which of a set of files failed.
  std::string file{};
  std::string key{};
  int line = 0;
  int column = 0;

  // The one line: each place, the file and the key, then what ("--scene: fig.json: mesh.fit:
  // not one of …").
  [[nodiscard]] std::string message() const {
    std::string out;
    for (const std::string& part : where) {
      out += part + ": ";
    }
    out += file.empty() ? "" : file + ": ";
    out += key.empty() ? "" : key + ": ";
    return out + what;
  }
  // What the line names first ("" where it names nothing but what is wrong).
  [[nodiscard]] const std::string& outermost() const {
    return !where.empty() ? where.front() : file.empty() ? key : file;
  }
};

// An error in the value at `key` of `file`: "FILE: KEY: WHAT" ("FILE: WHAT" without a key).
inline Error errorAt(const std::string& file, const std::string& key, const std::string& what) {
  Error error(what);
  error.file = file;
  error.key = key;
  return error;
}

// The error with `place` named before all it names already: "--matrix: " + its line. A place it
// names first already is not named twice.
inline Error withContext(const std::string& place, Error error) {
  if (error.outermost() != place) {
    error.where.insert(error.where.begin(), place);
  }
  return error;
}

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  [[nodiscard]] const T& value() const& {
    assert(ok() && "Result::value() called on an error");
    return std::get<T>(state_);
  }
  [[nodiscard]] T&& value() && {
    assert(ok() && "Result::value() called on an error");
    return std::get<T>(std::move(state_));
  }
  [[nodiscard]] const Error& error() const {
    assert(!ok() && "Result::error() called on a value");
    return std::get<Error>(state_);
  }

  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Error> state_;
};

// An operation that gives nothing back but can fail: `return {};` on success, an Error else.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error)  // NOLINT(google-explicit-constructor)
      : error_(std::move(error)), failed_(true) {}

  [[nodiscard]] bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }

  [[nodiscard]] const Error& error() const {
    assert(failed_ && "Result::error() called on a success");
    return error_;
  }

 private:
  Error error_{""};
  bool failed_ = false;
};

}  // namespace rotviz

// The propagate-on-error line. In a function that returns a Result (of any type):
//
//   ROTVIZ_TRY(writeManifest(path));                    // returns its Error, if it has one
//   ROTVIZ_TRY_ASSIGN(const Mesh mesh, loadMesh(path));  // else declares the value
//
// ROTVIZ_TRY_ASSIGN declares its left side in the enclosing scope, from the Result's value
// moved out; the Result itself has a name of its own, which nothing else uses.
#define ROTVIZ_TRY(...)                                                 \
  do {                                                                  \
    if (auto&& rotviz_try_result = (__VA_ARGS__); !rotviz_try_result) { \
      return rotviz_try_result.error();                                 \
    }                                                                   \
  } while (false)

#define ROTVIZ_TRY_CONCAT_INNER(a, b) a##b
#define ROTVIZ_TRY_CONCAT(a, b) ROTVIZ_TRY_CONCAT_INNER(a, b)
#define ROTVIZ_TRY_ASSIGN(declaration, ...) \
  ROTVIZ_TRY_ASSIGN_WITH(ROTVIZ_TRY_CONCAT(rotviz_try_result_, __LINE__), declaration, __VA_ARGS__)
// NOLINTBEGIN(bugprone-macro-parentheses): `declaration` is a declaration, not an expression
#define ROTVIZ_TRY_ASSIGN_WITH(result, declaration, ...) \
  auto result = (__VA_ARGS__);                           \
  if (!result) {                                         \
    return result.error();                               \
  }                                                      \
  declaration = std::move(result).value()
// NOLINTEND(bugprone-macro-parentheses)
