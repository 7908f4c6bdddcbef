#pragma once
// Errors raised by RouteGraph libraries. Everything derives from routegraph::Error so that a
// program's main() can catch one type and print one line.
#include <optional>
#include <stdexcept>
#include <string>

namespace routegraph {

/// Base of every exception thrown by RouteGraph.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input data: a file (or text) that cannot be read as what it claims to be.
/// what() is one line: "<source>:<line>: <message>", "<source>: <element>: <message>" or
/// "<source>: <message>", so that users can find the spot.
class InputError : public Error {
 public:
  /// source: file name (or "<stdin>"/"<string>"); line: 1-based line, if known;
  /// element: element or feature identifier, if known (used when no line is known).
  InputError(std::string source, std::optional<int> line, std::string element, std::string message);
  InputError(std::string source, std::string message);

  const std::string& source() const noexcept { return source_; }
  const std::optional<int>& line() const noexcept { return line_; }
  const std::string& element() const noexcept { return element_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string source_;
  std::optional<int> line_;
  std::string element_;
  std::string message_;
};

/// A caller broke a documented precondition (unknown id, out-of-range argument...).
class ContractError : public Error {
 public:
  using Error::Error;
};

/// A caller asked for something that makes no sense: a bad option value, an option of another
/// import kind, an unknown name. Libraries that read options throw it (importers/registry); the
/// command-line tool exits with status 2 for it.
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace routegraph
