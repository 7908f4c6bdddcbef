#pragma once
// Private to importers_svg: number and transform syntax, and the outline builder that turns
// element-space drawing commands into flattened polylines in root user units.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::importers::svg_detail {

using model::Vec2;

/// Bad syntax inside one attribute; the shape reader adds file, line and element.
class SyntaxError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// SVG matrix(a b c d e f): x' = a x + c y + e, y' = b x + d y + f.
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 apply(const Vec2& p) const { return {a * p.x() + c * p.y() + e, b * p.x() + d * p.y() + f}; }
  /// this * other: other is applied first.
  Affine operator*(const Affine& o) const {
    return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d,
            a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
  /// Largest factor by which the linear part stretches a vector (largest singular value).
  double max_stretch() const;
};

/// Reads numbers and command letters from SVG attribute text (path data, lists, transforms):
/// SVG's compact grammar, where "1.5.5" is two numbers and "-1-2" too.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}
  /// Skips whitespace and at most one comma (with whitespace around it).
  void skip_separators();
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  char take() { return text_[pos_++]; }
  bool number_follows() const;
  /// A finite number; throws SyntaxError naming the token otherwise.
  double number();
  /// An arc flag: '0' or '1', possibly without a following separator.
  bool flag();
  /// The text at the current position (up to 16 characters, to the next separator) for errors.
  std::string token() const;
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

/// A finite number with an optional unit (px, mm, cm, in, pt, pc -> px). Throws SyntaxError.
double parse_length(std::string_view text);
/// A whitespace/comma separated list of finite plain numbers. Throws SyntaxError.
std::vector<double> parse_number_list(std::string_view text);
/// A transform list: matrix translate scale rotate skewX skewY. Throws SyntaxError.
Affine parse_transform(std::string_view text);
/// viewBox -> viewport mapping (SVG 1.1 7.8) for a viewport of width x height.
Affine viewbox_transform(std::string_view view_box, std::string_view preserve_aspect_ratio,
                         double width, double height);

/// One flattened outline in root user units.
struct Outline {
  std::vector<Vec2> points;  ///< closing point not repeated
  bool closed = false;
};

/// Builds flattened outlines from drawing commands given in element space; `to_root` maps
/// element space to root user units, `tolerance` is in root user units.
class OutlineBuilder {
 public:
  OutlineBuilder(const Affine& to_root, double tolerance) : to_root_(to_root), tolerance_(tolerance) {}
  void move_to(const Vec2& p);
  void line_to(const Vec2& p);
  void cubic_to(const Vec2& c1, const Vec2& c2, const Vec2& p);
  void quad_to(const Vec2& c, const Vec2& p);
  /// SVG elliptical arc (endpoint parametrisation, implementation notes F.6.5/F.6.6).
  void arc_to(double rx, double ry, double rotation_deg, bool large_arc, bool sweep, const Vec2& p);
  void close();
  const Vec2& current() const { return current_; }
  const Vec2& subpath_start() const { return start_; }
  /// Outlines with at least two distinct points, in drawing order.
  std::vector<Outline> finish();

 private:
  void ensure_open();
  void emit(const Vec2& root_point);
  void flatten_cubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, int depth);
  void end_outline();

  Affine to_root_;
  double tolerance_;
  Vec2 current_{0, 0}, start_{0, 0};  // element space
  bool open_ = false;
  Outline outline_;
  std::vector<Outline> done_;
};

/// Runs SVG path data through `builder`. Throws SyntaxError naming the offending token.
void trace_path_data(std::string_view data, OutlineBuilder& builder);

}  // namespace routegraph::importers::svg_detail
