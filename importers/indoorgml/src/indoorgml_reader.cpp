// IndoorGML XML -> IndoorNetwork: States and Transitions of every SpaceLayer, by local
// element names (tinyxml2 does not resolve namespaces; prefixes vary between writers).
#include <tinyxml2.h>

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "routegraph/io/xml_error.hpp"
#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"

namespace routegraph::importers {
namespace {

using tinyxml2::XMLElement;

std::string_view local_name(const char* name) {
  std::string_view text(name);
  const auto colon = text.find(':');
  return colon == std::string_view::npos ? text : text.substr(colon + 1);
}

const XMLElement* child(const XMLElement& parent, std::string_view name) {
  for (const XMLElement* c = parent.FirstChildElement(); c; c = c->NextSiblingElement())
    if (local_name(c->Name()) == name) return c;
  return nullptr;
}

const char* attribute(const XMLElement& element, std::string_view name) {
  for (const auto* a = element.FirstAttribute(); a; a = a->Next())
    if (local_name(a->Name()) == name) return a->Value();
  return nullptr;
}

std::string element_label(const XMLElement& element) {
  const char* id = attribute(element, "id");
  return std::string(local_name(element.Name())) + (id ? std::string(" ") + id : std::string());
}

/// "#R1" or "file.gml#R1" -> "R1".
std::string href_target(const char* href) {
  std::string_view text(href ? href : "");
  const auto hash = text.rfind('#');
  return std::string(hash == std::string_view::npos ? text : text.substr(hash + 1));
}

class NetworkReader {
 public:
  explicit NetworkReader(const std::string& source) : source_(source) {}

  IndoorNetwork read(const XMLElement& root) {
    if (local_name(root.Name()) != "IndoorFeatures")
      throw InputError(source_, root.GetLineNum(), "", "root element is <" + std::string(root.Name()) +
                                                           ">, not IndoorFeatures (IndoorGML 1.0)");
    walk(root, nullptr);
    if (network_.states.empty())
      throw InputError(source_, "no navigation network: no State in MultiLayeredGraph/SpaceLayer/nodes");
    std::set<std::string> ids;
    for (const IndoorState& state : network_.states)
      if (!ids.insert(state.id).second) throw InputError(source_, state.line, "State " + state.id, "duplicate State id");
    for (const IndoorTransition& transition : network_.transitions)
      for (const std::string& end : {transition.from, transition.to})
        if (!ids.count(end))
          throw InputError(source_, transition.line, "Transition " + transition.id,
                           "connects unknown State '" + end + "'");
    return std::move(network_);
  }

 private:
  [[noreturn]] void fail(const XMLElement& element, const std::string& message) const {
    throw InputError(source_, element.GetLineNum(), element_label(element), message);
  }

  void walk(const XMLElement& element, const char* srs) {
    if (const char* here = attribute(element, "srsName")) srs = here;
    const std::string_view name = local_name(element.Name());
    if (name == "cellSpaceMember") {  // a cell: its attributes, not its solid
      for (const XMLElement* c = element.FirstChildElement(); c; c = c->NextSiblingElement()) read_cell(*c);
      return;
    }
    if (name == "cellSpaceBoundaryMember") return;  // boundaries: not read
    if (name == "State") return read_state(element, srs);
    if (name == "Transition") return read_transition(element, srs);
    for (const XMLElement* c = element.FirstChildElement(); c; c = c->NextSiblingElement()) walk(*c, srs);
  }

  std::vector<double> numbers(const XMLElement& owner, const XMLElement& element) const {
    std::vector<double> values;
    std::string_view text(element.GetText() ? element.GetText() : "");
    std::size_t i = 0;
    while (true) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size()) break;
      std::size_t end = i;
      while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
      double value = 0.0;
      const auto result = std::from_chars(text.data() + i, text.data() + end, value);
      if (result.ec != std::errc() || result.ptr != text.data() + end || !std::isfinite(value))
        fail(owner, "bad coordinate '" + std::string(text.substr(i, end - i)) + "' in " +
                        std::string(local_name(element.Name())));
      values.push_back(value);
      i = end;
    }
    return values;
  }

  void note_srs(const char* srs) {
    if (srs && !network_.srs_name) network_.srs_name = srs;
  }

  Eigen::Vector3d point_of(const std::vector<double>& v, std::size_t at, int dimension) {
    if (dimension == 3) network_.three_d = true;
    return {v[at], v[at + 1], dimension == 3 ? v[at + 2] : 0.0};
  }

  Eigen::Vector3d pos(const XMLElement& owner, const XMLElement& element) {
    const auto v = numbers(owner, element);
    if (v.size() != 2 && v.size() != 3)
      fail(owner, "gml:pos needs 2 or 3 numbers, not " + std::to_string(v.size()));
    if (dimension_ == 0) dimension_ = static_cast<int>(v.size());
    return point_of(v, 0, static_cast<int>(v.size()));
  }

  static std::optional<std::string> text_of(const XMLElement& parent, std::string_view name) {
    const XMLElement* c = child(parent, name);
    if (!c || !c->GetText()) return std::nullopt;
    std::string text = c->GetText();
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return std::nullopt;
    return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
  }

  void read_cell(const XMLElement& element) {
    IndoorCell cell;
    cell.line = element.GetLineNum();
    const char* id = attribute(element, "id");
    if (!id || !*id) return;  // a cell nothing can refer to
    cell.id = id;
    cell.type = std::string(local_name(element.Name()));
    cell.name = text_of(element, "name");
    cell.description = text_of(element, "description");
    cell.cell_class = text_of(element, "class");
    cell.function = text_of(element, "function");
    cell.usage = text_of(element, "usage");
    cell.level = text_of(element, "level");
    network_.cells.push_back(std::move(cell));
  }

  void read_state(const XMLElement& element, const char* srs) {
    IndoorState state;
    state.line = element.GetLineNum();
    const char* id = attribute(element, "id");
    if (!id || !*id) fail(element, "State without gml:id");
    state.id = id;
    if (const XMLElement* name = child(element, "name"); name && name->GetText()) state.name = name->GetText();
    if (const XMLElement* duality = child(element, "duality")) state.duality = href_target(attribute(*duality, "href"));
    state.description = text_of(element, "description");
    if (const XMLElement* geometry = child(element, "geometry")) {
      const XMLElement* point = child(*geometry, "Point");
      if (!point) fail(element, "State geometry is not a gml:Point");
      const char* point_srs = attribute(*point, "srsName");
      note_srs(point_srs ? point_srs : srs);
      const XMLElement* p = child(*point, "pos");
      if (!p) fail(element, "gml:Point without gml:pos");
      state.position = pos(element, *p);
    }
    network_.states.push_back(std::move(state));
  }

  void read_transition(const XMLElement& element, const char* srs) {
    IndoorTransition transition;
    transition.line = element.GetLineNum();
    const char* id = attribute(element, "id");
    if (!id || !*id) fail(element, "Transition without gml:id");
    transition.id = id;
    transition.name = text_of(element, "name");
    transition.description = text_of(element, "description");
    std::vector<std::string> ends;
    for (const XMLElement* c = element.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view name = local_name(c->Name());
      if (name == "connects") ends.push_back(href_target(attribute(*c, "href")));
      if (name == "weight") {
        const auto w = numbers(element, *c);
        if (w.size() != 1) fail(element, "weight is not one number");
        transition.weight = w[0];
      }
    }
    if (ends.size() != 2)
      fail(element, "a Transition connects exactly 2 States, this one " + std::to_string(ends.size()));
    transition.from = ends[0];
    transition.to = ends[1];
    if (const XMLElement* geometry = child(element, "geometry")) {
      const XMLElement* curve = child(*geometry, "LineString");
      if (!curve) fail(element, "Transition geometry is not a gml:LineString");
      const char* curve_srs = attribute(*curve, "srsName");
      note_srs(curve_srs ? curve_srs : srs);
      read_curve(element, *curve, transition.curve);
    }
    network_.transitions.push_back(std::move(transition));
  }

  void read_curve(const XMLElement& owner, const XMLElement& curve, std::vector<Eigen::Vector3d>& out) {
    for (const XMLElement* c = curve.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view name = local_name(c->Name());
      if (name == "pos") {
        out.push_back(pos(owner, *c));
      } else if (name == "posList") {
        // srsDimension on the list or the curve, else the dimension of the first gml:pos seen.
        const char* given = attribute(*c, "srsDimension");
        if (!given) given = attribute(curve, "srsDimension");
        const int dimension = given ? std::atoi(given) : (dimension_ ? dimension_ : 2);
        if (dimension != 2 && dimension != 3) fail(owner, "srsDimension must be 2 or 3");
        const auto v = numbers(owner, *c);
        if (v.size() % dimension != 0)
          fail(owner, "gml:posList of " + std::to_string(v.size()) + " numbers is not a list of " +
                          std::to_string(dimension) + "D points");
        for (std::size_t k = 0; k < v.size(); k += dimension) out.push_back(point_of(v, k, dimension));
      } else if (name == "coordinates" || name == "pointProperty") {
        fail(owner, "gml:" + std::string(name) + " in a LineString is not supported (use gml:pos or gml:posList)");
      }
    }
  }

  const std::string& source_;
  IndoorNetwork network_;
  int dimension_ = 0;  // of the first gml:pos
};

}  // namespace

IndoorNetwork parse_indoorgml_network(std::string_view text, const std::string& source) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(source, document.ErrorLineNum() > 0 ? document.ErrorLineNum() : 1, "", io::xml_error_text(document.ErrorID()));
  if (document.RootElement() == nullptr)  // only text, comments or a declaration (fuzz finding)
    throw InputError(source, 1, "", "no root element: not an IndoorGML document");
  return NetworkReader(source).read(*document.RootElement());
}

IndoorNetwork read_indoorgml_network(const std::filesystem::path& path) {
  return parse_indoorgml_network(io::read_file(path), path.string());
}

}  // namespace routegraph::importers
