#pragma once
// Shared by the libFuzzer targets (fuzz/README.md): the input as text or as a file, and the
// rule that a documented routegraph::Error is a fine answer to any input. Anything else (a
// crash, a sanitizer report, another exception such as std::bad_alloc or a library's own
// exception) ends the run as a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "routegraph/error.hpp"

namespace routegraph::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Writes the input to the file `name` (for readers that take a path; ".gz" selects the gzip
/// readers) in a folder of this process, /tmp/routegraph-fuzz-PID/; returns its path. The file
/// is overwritten by the next input.
inline std::string as_file(std::string_view bytes, const std::string& name) {
  const std::filesystem::path folder = "/tmp/routegraph-fuzz-" + std::to_string(::getpid());
  std::filesystem::create_directories(folder);
  const std::string path = (folder / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

/// Runs body; documented errors (InputError, ContractError, UsageError: every routegraph::Error)
/// are answers, not findings.
template <class Body>
int run(Body&& body) {
  try {
    body();
  } catch (const routegraph::Error&) {
  }
  return 0;
}

}  // namespace routegraph::fuzz
