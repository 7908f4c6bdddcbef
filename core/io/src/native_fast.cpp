// A fast path for reading native XML (docs/performance.md, issue 18): one pass over the text,
// no XML tree. It accepts only a strict, common subset of XML (what write_native() writes, and
// the usual hand-edited variations: either quote, blanks between attributes, an XML
// declaration, open/close or empty elements) and gives up on anything else: comments, DOCTYPE,
// CDATA, a byte-order mark, unknown entities, control characters in values, and every
// condition the full reader reports as an error. Giving up is never an error: parse_native()
// then runs the full tinyxml2 reader, which accepts or reports exactly as before. So this file
// decides nothing about validity; it only has to build the same graph as the full reader for
// the documents it accepts (tests/unit/io/test_native_fast.cpp compares the two).
#include "native_fast.hpp"

#include <array>
#include <initializer_list>

#include "routegraph/geo/local_frame.hpp"
#include "text.hpp"

namespace routegraph::io::detail {
namespace {

/// Thrown to leave the fast path; caught in parse_native_fast().
struct NotFast {};

[[noreturn]] void give_up() { throw NotFast{}; }

bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == ':'; }

struct Attribute {
  std::string_view name;
  std::string_view raw;  ///< between the quotes, entities not yet decoded
  bool has_entity = false;
};

/// A start tag: its name and attributes (at most kMaxAttributes; more: give up).
struct Tag {
  static constexpr std::size_t kMaxAttributes = 12;
  std::string_view name;
  std::array<Attribute, kMaxAttributes> attributes;
  std::size_t count = 0;
  bool empty = false;  ///< <name ... />

  const Attribute* find(std::string_view wanted) const {
    for (std::size_t i = 0; i < count; ++i)
      if (attributes[i].name == wanted) return &attributes[i];
    return nullptr;
  }
  /// Gives up unless every attribute is one of `allowed`.
  void allow(std::initializer_list<std::string_view> allowed) const {
    for (std::size_t i = 0; i < count; ++i) {
      bool known = false;
      for (std::string_view name : allowed) known = known || attributes[i].name == name;
      if (!known) give_up();
    }
  }
};

/// Decoded text of a value: the five named entities and character references below 0x80
/// (what write_native() writes for control characters); anything else gives up.
std::string decode(const Attribute& attribute) {
  if (!attribute.has_entity) return std::string(attribute.raw);
  std::string out;
  out.reserve(attribute.raw.size());
  const std::string_view raw = attribute.raw;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '&') {
      out += raw[i];
      continue;
    }
    const std::size_t end = raw.find(';', i);
    if (end == std::string_view::npos) give_up();
    const std::string_view entity = raw.substr(i + 1, end - i - 1);
    if (entity == "amp") out += '&';
    else if (entity == "lt") out += '<';
    else if (entity == "gt") out += '>';
    else if (entity == "quot") out += '"';
    else if (entity == "apos") out += '\'';
    else if (entity.size() >= 2 && entity.size() <= 6 && entity[0] == '#') {
      const bool hex = entity[1] == 'x';
      unsigned value = 0;
      const std::string_view digits = entity.substr(hex ? 2 : 1);
      if (digits.empty()) give_up();
      for (char c : digits) {
        unsigned digit;
        if (c >= '0' && c <= '9') digit = static_cast<unsigned>(c - '0');
        else if (hex && c >= 'a' && c <= 'f') digit = static_cast<unsigned>(c - 'a' + 10);
        else if (hex && c >= 'A' && c <= 'F') digit = static_cast<unsigned>(c - 'A' + 10);
        else give_up();
        value = value * (hex ? 16 : 10) + digit;
      }
      if (value == 0 || value >= 0x80) give_up();
      out += static_cast<char>(value);
    } else {
      give_up();
    }
    i = end;
  }
  return out;
}

double number(const Attribute& attribute) {
  const auto value = parse_number(attribute.has_entity ? std::string_view(decode(attribute)) : attribute.raw);
  if (!value) give_up();
  return *value;
}

std::optional<double> optional_number(const Tag& tag, std::string_view name) {
  const Attribute* a = tag.find(name);
  if (!a) return std::nullopt;
  return number(*a);
}

double required_number(const Tag& tag, std::string_view name) {
  const Attribute* a = tag.find(name);
  if (!a) give_up();
  return number(*a);
}

std::string required_text(const Tag& tag, std::string_view name) {
  const Attribute* a = tag.find(name);
  if (!a) give_up();
  return decode(*a);
}

std::optional<std::string> optional_text(const Tag& tag, std::string_view name) {
  const Attribute* a = tag.find(name);
  if (!a) return std::nullopt;
  return decode(*a);
}

std::optional<bool> optional_boolean(const Tag& tag, std::string_view name) {
  const Attribute* a = tag.find(name);
  if (!a) return std::nullopt;
  if (a->raw == "true") return true;
  if (a->raw == "false") return false;
  give_up();
}

class FastReader {
 public:
  explicit FastReader(std::string_view text) : text_(text) {}

  model::Graph read() {
    skip_blanks();
    if (text_.substr(pos_, 5) == "<?xml") {  // the declaration, as tinyxml2 takes it: up to "?>"
      const std::size_t end = text_.find("?>", pos_);
      if (end == std::string_view::npos || text_.substr(pos_, end - pos_).find('<', 1) != std::string_view::npos) give_up();
      pos_ = end + 2;
      skip_blanks();
    }
    const Tag root = read_start_tag();
    if (root.name != "routegraph") give_up();
    model::Graph graph = read_root(root);
    skip_blanks();
    if (pos_ != text_.size()) give_up();
    return graph;
  }

 private:
  void skip_blanks() {
    while (pos_ < text_.size() && is_blank_char(text_[pos_])) ++pos_;
  }

  char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

  std::string_view read_name() {
    const std::size_t start = pos_;
    if (!is_name_start(at(pos_))) give_up();
    while (is_name_char(at(pos_))) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  /// At '<' of a start tag; leaves pos_ after its '>'.
  Tag read_start_tag() {
    if (at(pos_) != '<') give_up();
    ++pos_;
    Tag tag;
    tag.name = read_name();
    for (;;) {
      const std::size_t before = pos_;
      skip_blanks();
      const char c = at(pos_);
      if (c == '>') {
        ++pos_;
        return tag;
      }
      if (c == '/') {
        if (at(pos_ + 1) != '>') give_up();
        pos_ += 2;
        tag.empty = true;
        return tag;
      }
      if (pos_ == before || tag.count == Tag::kMaxAttributes) give_up();  // no blank before the attribute
      Attribute attribute;
      attribute.name = read_name();
      skip_blanks();
      if (at(pos_) != '=') give_up();
      ++pos_;
      skip_blanks();
      const char quote = at(pos_);
      if (quote != '"' && quote != '\'') give_up();
      const std::size_t start = ++pos_;
      for (;; ++pos_) {
        if (pos_ >= text_.size()) give_up();
        const char v = text_[pos_];
        if (v == quote) break;
        if (v == '<' || static_cast<unsigned char>(v) < 0x20) give_up();
        if (v == '&') attribute.has_entity = true;
      }
      attribute.raw = text_.substr(start, pos_ - start);
      ++pos_;
      if (tag.find(attribute.name)) give_up();  // a duplicate attribute is a syntax error
      tag.attributes[tag.count++] = attribute;
    }
  }

  /// Calls on_child(tag) for each child element of the open element `parent` (blanks only in
  /// between) and consumes its end tag. For an empty element, does nothing.
  template <typename OnChild>
  void for_each_child(const Tag& parent, OnChild&& on_child) {
    if (parent.empty) return;
    for (;;) {
      skip_blanks();
      if (at(pos_) != '<') give_up();  // text, or the end of the file
      const char next = at(pos_ + 1);
      if (next == '/') {
        pos_ += 2;
        if (read_name() != parent.name || at(pos_) != '>') give_up();
        ++pos_;
        return;
      }
      if (next == '!' || next == '?') give_up();  // comment, CDATA, DOCTYPE, instruction
      on_child(read_start_tag());
    }
  }

  /// An element that must have no children.
  void leaf(const Tag& tag) {
    for_each_child(tag, [](const Tag&) { give_up(); });
  }

  model::Graph read_root(const Tag& root) {
    root.allow({"version", "name", "georeferenced"});
    const Attribute* version = root.find("version");
    if (!version || number(*version) != 1.0) give_up();
    model::Graph graph;
    graph.name = optional_text(root, "name").value_or("");
    const bool declared = optional_boolean(root, "georeferenced").value_or(false);
    bool seen_nodes = false, seen_corridors = false, seen_levels = false;
    for_each_child(root, [&](const Tag& child) {
      if (child.name == "origin") {
        if (graph.origin) give_up();
        graph.origin = read_origin(child);
      } else if (child.name == "levels" && !seen_levels) {
        seen_levels = true;
        child.allow({});
        for_each_child(child, [&](const Tag& level) { graph.levels.push_back(read_level(level)); });
      } else if (child.name == "nodes" && !seen_nodes) {
        seen_nodes = true;
        child.allow({});
        graph.nodes.reserve(count_tags("<node "));
        for_each_child(child, [&](const Tag& node) { graph.nodes.push_back(read_node(node)); });
      } else if (child.name == "corridors" && !seen_corridors) {
        seen_corridors = true;
        child.allow({});
        graph.corridors.reserve(count_tags("<corridor "));
        for_each_child(child, [&](const Tag& corridor) { graph.corridors.push_back(read_corridor(corridor)); });
      } else {
        give_up();
      }
    });
    if (declared && !graph.origin) give_up();  // the full reader names the error
    return graph;
  }

  // An upper bound of the elements to come ('<' cannot occur unescaped in attribute values; a
  // comment may add a few), so that the vectors of a large graph are not grown by copying
  // (growing them was a third of the native read at 10^5 nodes, in moves and fresh pages).
  std::size_t count_tags(std::string_view opening) const {
    std::size_t count = 0;
    for (std::size_t at = text_.find(opening, pos_); at != std::string_view::npos; at = text_.find(opening, at + 1))
      ++count;
    return count;
  }

  model::GeoOrigin read_origin(const Tag& tag) {
    tag.allow({"lat", "lon", "alt"});
    leaf(tag);
    model::GeoOrigin origin;
    origin.lat = required_number(tag, "lat");
    origin.lon = required_number(tag, "lon");
    origin.alt = optional_number(tag, "alt").value_or(0.0);
    if (!geo::is_valid_latlon(origin.lat, origin.lon)) give_up();
    return origin;
  }

  model::Level read_level(const Tag& tag) {
    if (tag.name != "level") give_up();
    tag.allow({"id", "elevation", "name"});
    leaf(tag);
    model::Level level;
    level.id = required_text(tag, "id");
    level.elevation = optional_number(tag, "elevation");
    level.name = optional_text(tag, "name");
    return level;
  }

  model::Node read_node(const Tag& tag) {
    if (tag.name != "node") give_up();
    tag.allow({"id", "x", "y", "name", "level"});
    leaf(tag);
    model::Node node;
    node.id = required_text(tag, "id");
    node.position = {required_number(tag, "x"), required_number(tag, "y")};
    node.name = optional_text(tag, "name");
    node.level = optional_text(tag, "level");
    return node;
  }

  model::Corridor read_corridor(const Tag& tag) {
    if (tag.name != "corridor") give_up();
    tag.allow({"id", "from", "to", "width", "length", "oneway", "name", "vertical", "shaft"});
    model::Corridor corridor;
    corridor.id = required_text(tag, "id");
    corridor.from = required_text(tag, "from");
    corridor.to = required_text(tag, "to");
    corridor.width = optional_number(tag, "width");
    corridor.measured_length = optional_number(tag, "length");
    corridor.oneway = optional_boolean(tag, "oneway").value_or(false);
    corridor.name = optional_text(tag, "name");
    if (auto kind_text = optional_text(tag, "vertical")) {
      auto kind = model::parse_vertical_kind(*kind_text);
      if (!kind) give_up();
      corridor.vertical = model::VerticalLink{*kind, optional_text(tag, "shaft").value_or("")};
    } else if (tag.find("shaft")) {
      give_up();
    }
    for_each_child(tag, [&](const Tag& child) {
      leaf(child);
      if (child.name == "point") {
        child.allow({"x", "y"});
        corridor.geometry.emplace_back(required_number(child, "x"), required_number(child, "y"));
      } else if (child.name == "source") {
        child.allow({"id"});
        corridor.provenance.push_back(required_text(child, "id"));
      } else {
        give_up();
      }
    });
    return corridor;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<model::Graph> parse_native_fast(std::string_view text) {
  try {
    return FastReader(text).read();
  } catch (const NotFast&) {
    return std::nullopt;
  }
}

}  // namespace routegraph::io::detail
