// File access and format dispatch: reading whole files, atomic replacement, graph read/write.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::io {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

/// Owns an open descriptor and the temporary file's name; removes the file unless released.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    const auto directory = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    int error = 0;
    for (int attempt = 0; attempt < 100; ++attempt) {
      // Hidden, in the target's directory (rename must not cross file systems), unique per
      // process, thread and attempt; O_EXCL guarantees we never reuse someone else's file.
      std::ostringstream name;
      name << '.' << target.filename().string() << ".tmp-" << ::getpid() << '-' << stamp << '-' << counter++;
      path_ = directory / name.str();
      descriptor_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (descriptor_ >= 0) return;
      error = errno;
      if (error != EEXIST) break;
    }
    throw Error("cannot write " + quoted(target) + ": cannot create a temporary file in " +
                quoted(directory) + ": " + std::strerror(error));
  }
  ~TemporaryFile() {
    if (descriptor_ >= 0) ::close(descriptor_);
    if (!released_) ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  int descriptor() const { return descriptor_; }
  const std::filesystem::path& path() const { return path_; }
  /// Closes the descriptor; returns false (errno set) if the close reported a write error.
  bool close() {
    int result = ::close(descriptor_);
    descriptor_ = -1;
    return result == 0;
  }
  void release() { released_ = true; }

 private:
  std::filesystem::path path_;
  int descriptor_ = -1;
  bool released_ = false;
};

void write_all(int descriptor, std::string_view content) {
  while (!content.empty()) {
    ssize_t written = ::write(descriptor, content.data(), content.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category());
    }
    content.remove_prefix(static_cast<std::size_t>(written));
  }
}

/// Makes the rename durable; failure is harmless for correctness, so it is ignored.
void sync_directory(const std::filesystem::path& directory) {
  int descriptor = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (descriptor < 0) return;
  ::fsync(descriptor);
  ::close(descriptor);
}

}  // namespace

Format format_from_path(const std::filesystem::path& path) {
  const std::string extension = lower_extension(path);
  if (extension == ".rgx" || extension == ".xml") return Format::native;
  if (extension == ".geojson" || extension == ".json") return Format::geojson;
  if (extension == ".svg") return Format::svg;
  if (extension == ".dot" || extension == ".gv") return Format::dot;
  throw ContractError("unknown file type " + quoted(path) +
                      ": use .rgx or .xml (native), .geojson or .json, .svg, .dot or .gv");
}

std::string_view format_name(Format format) noexcept {
  switch (format) {
    case Format::native: return "native XML";
    case Format::geojson: return "graph GeoJSON";
    case Format::svg: return "SVG";
    case Format::dot: return "GraphViz DOT";
  }
  return "unknown";
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path.string(), "is a directory, not a file");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream content;
  content << stream.rdbuf();
  if (stream.bad()) throw InputError(path.string(), std::string("cannot read: ") + std::strerror(errno));
  return std::move(content).str();
}

namespace {

/// Writes `content` to a fresh temporary beside `path` (flushed and closed); returns its name.
/// The caller owns the temporary from then on. Throws Error (nothing left behind) on failure.
std::filesystem::path write_temporary(const std::filesystem::path& path, std::string_view content) {
  std::error_code status_error;
  if (std::filesystem::is_directory(path, status_error))
    throw Error("cannot write " + quoted(path) + ": it is a directory");
  TemporaryFile temporary(path);
  try {
    write_all(temporary.descriptor(), content);
    if (::fsync(temporary.descriptor()) != 0) throw std::system_error(errno, std::generic_category());
    if (!temporary.close()) throw std::system_error(errno, std::generic_category());
  } catch (const std::system_error& failure) {
    throw Error("cannot write " + quoted(path) + ": " + failure.code().message());
  }
  temporary.release();
  return temporary.path();
}

/// The PID in a temporary's name `.NAME.tmp-PID-STAMP-COUNT` of `target`, or 0 if `name` is not one.
pid_t temporary_pid(const std::string& name, const std::string& target_name) {
  const std::string prefix = '.' + target_name + ".tmp-";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  // The rest must be three runs of digits joined by '-'.
  std::size_t at = prefix.size(), runs = 0;
  long long pid = 0;
  while (at < name.size()) {
    const std::size_t begin = at;
    while (at < name.size() && std::isdigit(static_cast<unsigned char>(name[at]))) ++at;
    if (at == begin) return 0;
    if (runs == 0) {
      if (at - begin > 9) return 0;
      pid = std::stoll(name.substr(begin, at - begin));
    }
    ++runs;
    if (at < name.size()) {
      if (name[at] != '-') return 0;
      ++at;
      if (at == name.size()) return 0;
    }
  }
  return runs == 3 && pid > 0 ? static_cast<pid_t>(pid) : 0;
}

bool process_alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

}  // namespace

std::size_t remove_stale_temporaries(const std::filesystem::path& target) noexcept {
  std::size_t removed = 0;
  try {
    const auto directory = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    const std::string target_name = target.filename().string();
    std::error_code error;
    std::filesystem::directory_iterator it(directory, error), end;
    std::vector<std::filesystem::path> stale;
    for (; !error && it != end; it.increment(error)) {
      const std::string name = it->path().filename().string();
      const pid_t pid = temporary_pid(name, target_name);
      if (pid == 0 || pid == ::getpid() || process_alive(pid)) continue;
      std::error_code type_error;
      if (!it->is_regular_file(type_error)) continue;
      stale.push_back(it->path());
    }
    for (const auto& path : stale)
      if (::unlink(path.c_str()) == 0) ++removed;
  } catch (...) {  // best effort: a failed clean-up never fails the write
  }
  return removed;
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  OutputSet outputs;
  outputs.stage(path, content);
  outputs.commit();
}

OutputSet::~OutputSet() { discard(); }

void OutputSet::discard() noexcept {
  for (const Staged& staged : staged_) ::unlink(staged.temporary.c_str());
  staged_.clear();
}

void OutputSet::stage(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path temporary = write_temporary(path, content);
  const auto same = std::find_if(staged_.begin(), staged_.end(), [&](const Staged& s) { return s.target == path; });
  if (same != staged_.end()) {  // the later content wins, as with two writes
    ::unlink(same->temporary.c_str());
    same->temporary = std::move(temporary);
    return;
  }
  try {
    staged_.push_back({path, temporary});
  } catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
}

void OutputSet::commit() {
  std::vector<std::filesystem::path> directories;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    if (::rename(staged_[i].temporary.c_str(), staged_[i].target.c_str()) != 0) {
      const int error = errno;
      const std::filesystem::path target = staged_[i].target;
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));  // renamed: no longer ours
      discard();
      throw Error("cannot write " + quoted(target) + ": " + std::strerror(error));
    }
    directories.push_back(staged_[i].target.parent_path());
  }
  std::vector<Staged> committed = std::move(staged_);
  staged_.clear();
  std::sort(directories.begin(), directories.end());
  directories.erase(std::unique(directories.begin(), directories.end()), directories.end());
  for (const auto& directory : directories) sync_directory(directory);
  for (const Staged& staged : committed) remove_stale_temporaries(staged.target);
}

model::Graph parse_graph(std::string_view text, Format format, const std::string& source) {
  switch (format) {
    case Format::native: return parse_native(text, source);
    case Format::geojson: return parse_geojson(text, source);
    case Format::svg:
    case Format::dot: break;
  }
  throw ContractError("cannot read a graph from " + std::string(format_name(format)) + " (" + source +
                      "); RouteGraph reads native XML (.rgx, .xml) and graph GeoJSON (.geojson, .json)");
}

model::Graph read_graph(const std::filesystem::path& path) {
  const Format format = format_from_path(path);
  if (format == Format::svg || format == Format::dot) return parse_graph({}, format, path.string());
  return parse_graph(read_file(path), format, path.string());
}

std::string serialise_graph(const model::Graph& graph, Format format) {
  switch (format) {
    case Format::native: return write_native(graph);
    case Format::geojson: return write_geojson(graph);
    case Format::svg: return write_svg(graph);
    case Format::dot: return write_dot(graph);
  }
  throw ContractError("unknown format");
}

void write_graph(const model::Graph& graph, const std::filesystem::path& path) {
  write_file_atomic(path, serialise_graph(graph, format_from_path(path)));
}

}  // namespace routegraph::io
