#pragma once
// Streams the top-level children of an XML root element (<osm> ... </osm>) one at a time, so
// that a file of hundreds of MB is never held or parsed whole (not installed).
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace routegraph::importers::detail {

/// One child of the root: its element name, its whole text ("<way ...> ... </way>" or
/// "<node .../>"), valid until the next call of next(), and the 1-based line it starts on.
struct XmlChild {
  std::string_view name;
  std::string_view text;
  int line = 1;
};

class XmlChildStream {
 public:
  /// `read` fills up to `size` bytes at `buffer` and returns how many (0 at the end).
  /// `source` names the input in errors; `root` is the expected root element name.
  using Reader = std::function<std::size_t(char* buffer, std::size_t size)>;
  XmlChildStream(Reader read, std::string source, std::string root);

  /// The next child element. false once the root is closed. Throws InputError for a missing or
  /// wrong root, binary data, stray closing tags, and text that ends before an element or the
  /// root is closed (truncated file), with the line.
  bool next(XmlChild& child);
  /// Bytes read from the input so far.
  std::size_t bytes_read() const noexcept { return bytes_read_; }
  /// Called after every chunk read with bytes_read().
  std::function<void(std::size_t)> on_chunk;

 private:
  bool fill();  // reads one more chunk; false at the end of input
  [[noreturn]] void fail(int line, const std::string& message) const;
  [[noreturn]] void fail_truncated(int line, std::string_view what) const;
  void consume(std::size_t end);  // moves pos_ to `end`, counting lines

  Reader read_;
  std::string source_, root_;
  std::string buffer_;
  std::size_t pos_ = 0;
  int line_ = 1;  // line at pos_
  std::size_t bytes_read_ = 0;
  bool eof_ = false;
  bool root_open_ = false, root_closed_ = false;
};

}  // namespace routegraph::importers::detail
