// Top-level children of an XML root, one at a time (xml_stream.hpp).
//
// Only what is needed to find where each child ends is scanned here (comments, processing
// instructions, quoted attribute values, the child's closing tag); the child itself is then
// parsed by a real XML parser. Children of the root must not nest an element of their own
// name, which holds for OSM (<node>, <way>, <relation> hold <tag>, <nd>, <member>).
#include "xml_stream.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

#include "routegraph/error.hpp"

namespace routegraph::importers::detail {
namespace {

constexpr std::size_t kChunkBytes = std::size_t{4} << 20;
constexpr std::size_t kFirstChunkBytes = std::size_t{64} << 10;

bool is_name_end(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '/' || c == '>';
}

/// End (index of '>') of the tag starting at `from` ('<'), skipping quoted attribute values,
/// where '>' is allowed; npos if not in the buffer.
std::size_t tag_end(std::string_view text, std::size_t from) {
  char quote = 0;
  for (std::size_t i = from + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return i;
    } else if (c == '<') {
      return std::string_view::npos - 1;  // a new tag before this one ended: malformed
    }
  }
  return std::string_view::npos;
}

}  // namespace

XmlChildStream::XmlChildStream(Reader read, std::string source, std::string root)
    : read_(std::move(read)), source_(std::move(source)), root_(std::move(root)) {}

void XmlChildStream::fail(int line, const std::string& message) const {
  throw InputError(source_, line, "", message);
}

void XmlChildStream::fail_truncated(int line, std::string_view what) const {
  fail(line, std::string(what) + " is not closed: the file ends inside it (truncated file?)");
}

bool XmlChildStream::fill() {
  if (eof_) return false;
  if (pos_ > 0) {  // drop what was consumed so that the buffer stays one chunk plus one element
    buffer_.erase(0, pos_);
    pos_ = 0;
  }
  // Chunks grow from 64 KB to kChunkBytes with what was read, so that a small file does not
  // zero-fill 4 MB twice (the fuzz target ran at 2 inputs a second under ASan).
  const std::size_t chunk = std::min(kChunkBytes, std::max(kFirstChunkBytes, bytes_read_));
  const std::size_t old_size = buffer_.size();
  buffer_.resize(old_size + chunk);
  const std::size_t got = read_(buffer_.data() + old_size, chunk);
  buffer_.resize(old_size + got);
  if (got == 0) {
    eof_ = true;
    return false;
  }
  if (const void* nul = std::memchr(buffer_.data() + old_size, '\0', got)) {
    const auto at = static_cast<std::size_t>(static_cast<const char*>(nul) - buffer_.data());
    const int line = line_ + static_cast<int>(std::count(buffer_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                                         buffer_.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    fail(line, "binary data (NUL byte), not XML (an .osm.pbf file? only OSM XML is read)");
  }
  bytes_read_ += got;
  if (on_chunk) on_chunk(bytes_read_);
  return true;
}

void XmlChildStream::consume(std::size_t end) {
  line_ += static_cast<int>(std::count(buffer_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                       buffer_.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
  pos_ = end;
}

bool XmlChildStream::next(XmlChild& child) {
  if (root_closed_) return false;
  for (;;) {
    const std::string_view text(buffer_);
    const std::size_t open = text.find('<', pos_);
    if (open == std::string_view::npos) {
      consume(text.size());
      if (fill()) continue;
      if (!root_open_) fail(line_, "no <" + root_ + "> element: not an OSM XML file (empty or truncated?)");
      fail_truncated(line_, "the root <" + root_ + ">");
    }
    consume(open);
    // Returns the end (one past) of `terminator` after `from`, or nullopt if more text is needed.
    const auto find_end = [&](std::string_view terminator, std::size_t from) -> std::optional<std::size_t> {
      const std::size_t at = text.find(terminator, from);
      if (at == std::string_view::npos) return std::nullopt;
      return at + terminator.size();
    };
    std::optional<std::size_t> end;
    const std::string_view rest = text.substr(open);
    if (rest.size() < 4) {  // too short to tell what starts here
      if (fill()) continue;
      fail_truncated(line_, "a tag");
    }
    if (rest.starts_with("<?")) {
      end = find_end("?>", open + 2);
      if (!end && !fill()) fail_truncated(line_, "a processing instruction <?...?>");
    } else if (rest.starts_with("<!--")) {
      end = find_end("-->", open + 4);
      if (!end && !fill()) fail_truncated(line_, "a comment <!--...-->");
    } else if (rest.starts_with("<!")) {
      end = find_end(">", open + 2);
      if (!end && !fill()) fail_truncated(line_, "a declaration <!...>");
    } else if (rest.starts_with("</")) {
      end = find_end(">", open + 2);
      if (!end) {
        if (!fill()) fail_truncated(line_, "a closing tag");
        continue;
      }
      std::string_view name = text.substr(open + 2, *end - 1 - (open + 2));
      while (!name.empty() && is_name_end(name.back())) name.remove_suffix(1);
      if (root_open_ && name == root_) {
        consume(*end);
        root_closed_ = true;
        return false;
      }
      fail(line_, "unexpected closing tag </" + std::string(name) + ">");
    } else {
      std::size_t name_end = open + 1;
      while (name_end < text.size() && !is_name_end(text[name_end])) ++name_end;
      const std::size_t start_end = tag_end(text, open);
      if (start_end == std::string_view::npos - 1)
        fail(line_, "malformed tag <" + std::string(text.substr(open + 1, name_end - open - 1)) +
                        ": '<' before its closing '>'");
      if (start_end == std::string_view::npos) {
        // fill() may move the buffer that `text` views: copy the name first.
        const std::string opened(text.substr(open + 1, name_end - open - 1));
        if (fill()) continue;
        fail_truncated(line_, "the element <" + opened + ">");
      }
      const std::string_view name = text.substr(open + 1, name_end - open - 1);
      const bool self_closing = text[start_end - 1] == '/';
      if (!root_open_) {
        if (name != root_)
          fail(line_, "root element is <" + std::string(name) + ">, expected <" + root_ + ">: not an OSM XML file");
        root_open_ = true;
        root_closed_ = self_closing;
        consume(start_end + 1);
        if (root_closed_) return false;
        continue;
      }
      if (self_closing) {
        end = start_end + 1;
      } else {
        // The child's closing tag: "</name" then optional blanks and '>'.
        const std::string closing = "</" + std::string(name);
        for (std::size_t from = start_end + 1;;) {
          const std::size_t at = text.find(closing, from);
          if (at == std::string_view::npos) break;
          std::size_t after = at + closing.size();
          while (after < text.size() && (text[after] == ' ' || text[after] == '\t' || text[after] == '\r' ||
                                         text[after] == '\n'))
            ++after;
          if (after < text.size() && text[after] == '>') {
            end = after + 1;
            break;
          }
          if (after >= text.size()) break;  // may continue in the next chunk
          from = at + 1;                    // a longer name such as </ways
        }
        if (!end) {
          const std::string opened(name);  // fill() may move the buffer that `name` views
          if (!fill()) fail_truncated(line_, "the element <" + opened + "> opened here");
        }
      }
      if (end) {
        child.name = text.substr(open + 1, name_end - open - 1);
        child.text = text.substr(open, *end - open);
        child.line = line_;
        consume(*end);
        return true;
      }
      continue;
    }
    if (end) consume(*end);  // prolog, comment or declaration: skipped
  }
}

}  // namespace routegraph::importers::detail
