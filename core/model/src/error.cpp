#include "routegraph/error.hpp"

namespace routegraph {
namespace {
std::string format(const std::string& source, const std::optional<int>& line,
                   const std::string& element, const std::string& message) {
  std::string out = source.empty() ? std::string("<input>") : source;
  if (line) out += ":" + std::to_string(*line);
  out += ": ";
  if (!element.empty()) out += element + ": ";
  out += message;
  return out;
}
}  // namespace

InputError::InputError(std::string source, std::optional<int> line, std::string element,
                       std::string message)
    : Error(format(source, line, element, message)),
      source_(std::move(source)),
      line_(line),
      element_(std::move(element)),
      message_(std::move(message)) {}

InputError::InputError(std::string source, std::string message)
    : InputError(std::move(source), std::nullopt, std::string(), std::move(message)) {}

}  // namespace routegraph
