// SVG attribute syntax: numbers, lengths, number lists, transform lists and viewBox mapping.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "routegraph/model/planar.hpp"
#include "svg_geometry.hpp"

namespace routegraph::importers::svg_detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

}  // namespace

double Affine::max_stretch() const {
  // Largest singular value of [[a c] [b d]]: sqrt of the larger eigenvalue of M^T M.
  const double p = a * a + b * b, q = a * c + b * d, r = c * c + d * d;
  const double mean = 0.5 * (p + r), spread = std::hypot(0.5 * (p - r), q);
  return std::sqrt(mean + spread);
}

void Scanner::skip_separators() {
  while (!at_end() && is_space(peek())) ++pos_;
  if (!at_end() && peek() == ',') {
    ++pos_;
    while (!at_end() && is_space(peek())) ++pos_;
  }
}

bool Scanner::number_follows() const {
  if (at_end()) return false;
  const char c = peek();
  return is_digit(c) || c == '.' || c == '-' || c == '+';
}

std::string Scanner::token() const {
  if (at_end()) return "end of data";
  std::size_t end = pos_ + 1;
  while (end < text_.size() && end - pos_ < 16 && !is_space(text_[end]) && text_[end] != ',') ++end;
  return std::string(text_.substr(pos_, end - pos_));
}

void Scanner::fail(const std::string& what) const {
  throw SyntaxError(what + " at '" + token() + "' (character " + std::to_string(pos_ + 1) + ")");
}

double Scanner::number() {
  // sign? (digits ('.' digits?)? | '.' digits) (('e'|'E') sign? digits)?
  const std::size_t begin = pos_;
  std::size_t i = pos_;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < text_.size() && is_digit(text_[i])) ++i;
    return i > from;
  };
  if (i < text_.size() && (text_[i] == '+' || text_[i] == '-')) ++i;
  bool mantissa = digits();
  if (i < text_.size() && text_[i] == '.') {
    ++i;
    mantissa = digits() || mantissa;
  }
  if (!mantissa) fail("expected a number");
  if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
    std::size_t mark = i++;
    if (i < text_.size() && (text_[i] == '+' || text_[i] == '-')) ++i;
    if (!digits()) i = mark;  // "1em": the 'e' is not an exponent
  }
  std::size_t from = begin + (text_[begin] == '+' ? 1 : 0);
  double value = 0.0;
  const auto result = std::from_chars(text_.data() + from, text_.data() + i, value);
  if (result.ec != std::errc() || result.ptr != text_.data() + i || !std::isfinite(value))
    fail("number out of range");
  pos_ = i;
  return value;
}

bool Scanner::flag() {
  if (peek() != '0' && peek() != '1') fail("expected an arc flag 0 or 1");
  return take() == '1';
}

double parse_length(std::string_view text) {
  text = trim(text);
  Scanner scanner(text);
  const double value = scanner.number();
  std::string unit;
  while (!scanner.at_end()) unit += static_cast<char>(std::tolower(static_cast<unsigned char>(scanner.take())));
  static const std::pair<const char*, double> units[] = {
      {"", 1.0}, {"px", 1.0}, {"mm", 96.0 / 25.4}, {"cm", 96.0 / 2.54},
      {"in", 96.0}, {"pt", 96.0 / 72.0}, {"pc", 16.0}};
  for (const auto& [name, px] : units)
    if (unit == name) return value * px;
  throw SyntaxError("unsupported unit '" + unit + "' in '" + std::string(text) + "'");
}

std::vector<double> parse_number_list(std::string_view text) {
  Scanner scanner(trim(text));
  std::vector<double> values;
  while (!scanner.at_end()) {
    values.push_back(scanner.number());
    scanner.skip_separators();
  }
  return values;
}

Affine parse_transform(std::string_view text) {
  Scanner scanner(text);
  Affine total;
  scanner.skip_separators();
  while (!scanner.at_end()) {
    std::string name;
    while (!scanner.at_end() && std::isalpha(static_cast<unsigned char>(scanner.peek()))) name += scanner.take();
    while (!scanner.at_end() && is_space(scanner.peek())) scanner.take();
    if (name.empty() || scanner.peek() != '(') scanner.fail("expected a transform like translate(...)");
    scanner.take();
    std::vector<double> args;
    scanner.skip_separators();
    while (!scanner.at_end() && scanner.peek() != ')') {
      args.push_back(scanner.number());
      scanner.skip_separators();
    }
    if (scanner.at_end()) scanner.fail("missing ')' after " + name);
    scanner.take();
    auto need = [&](std::initializer_list<std::size_t> counts) {
      if (std::find(counts.begin(), counts.end(), args.size()) == counts.end())
        throw SyntaxError(name + "() with " + std::to_string(args.size()) + " numbers");
    };
    Affine step;
    if (name == "matrix") {
      need({6});
      step = {args[0], args[1], args[2], args[3], args[4], args[5]};
    } else if (name == "translate") {
      need({1, 2});
      step.e = args[0];
      step.f = args.size() == 2 ? args[1] : 0.0;
    } else if (name == "scale") {
      need({1, 2});
      step.a = args[0];
      step.d = args.size() == 2 ? args[1] : args[0];
    } else if (name == "rotate") {
      need({1, 3});
      const double t = model::deg_to_rad(args[0]);
      const Affine turn{std::cos(t), std::sin(t), -std::sin(t), std::cos(t), 0, 0};
      if (args.size() == 3) {
        step = Affine{1, 0, 0, 1, args[1], args[2]} * turn * Affine{1, 0, 0, 1, -args[1], -args[2]};
      } else {
        step = turn;
      }
    } else if (name == "skewX") {
      need({1});
      step.c = std::tan(model::deg_to_rad(args[0]));
    } else if (name == "skewY") {
      need({1});
      step.b = std::tan(model::deg_to_rad(args[0]));
    } else {
      throw SyntaxError("unknown transform '" + name + "'");
    }
    total = total * step;
    scanner.skip_separators();
  }
  return total;
}

Affine viewbox_transform(std::string_view view_box, std::string_view preserve_aspect_ratio,
                         double width, double height) {
  const std::vector<double> box = parse_number_list(view_box);
  if (box.size() != 4) throw SyntaxError("viewBox needs 4 numbers, not " + std::to_string(box.size()));
  if (!(box[2] > 0 && box[3] > 0)) throw SyntaxError("viewBox width and height must be > 0");
  double sx = width / box[2], sy = height / box[3];
  std::string_view par = trim(preserve_aspect_ratio);
  if (par.substr(0, 5) == "defer") par = trim(par.substr(5));
  const std::string_view align = par.empty() ? "xMidYMid" : par.substr(0, par.find(' '));
  const bool slice = par.find("slice") != std::string_view::npos;
  double tx = 0.0, ty = 0.0;
  if (align != "none") {
    if (align.size() != 8 || align[0] != 'x' || align[4] != 'Y')
      throw SyntaxError("bad preserveAspectRatio '" + std::string(preserve_aspect_ratio) + "'");
    const double s = slice ? std::max(sx, sy) : std::min(sx, sy);
    sx = sy = s;
    auto offset = [](std::string_view where, double room) {
      if (where == "Min") return 0.0;
      if (where == "Mid") return room / 2.0;
      if (where == "Max") return room;
      throw SyntaxError("bad preserveAspectRatio alignment '" + std::string(where) + "'");
    };
    tx = offset(align.substr(1, 3), width - box[2] * s);
    ty = offset(align.substr(5, 3), height - box[3] * s);
  }
  return {sx, 0, 0, sy, tx - box[0] * sx, ty - box[1] * sy};
}

}  // namespace routegraph::importers::svg_detail
