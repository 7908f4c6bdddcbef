// Builds a small route graph in code - a T-shaped hallway with a side room - and prints its
// junctions: for each, where the robot comes from, where it turns, where it goes, the signed
// turn angle (degrees, positive = left) and the length of the corridor it turns into.
//
// Usage: example_build_graph          (no arguments; exit 0)
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "routegraph/error.hpp"
#include "routegraph/model/edit.hpp"
#include "routegraph/model/topology.hpp"

using namespace routegraph;

// A two-way corridor of the given free width (metres); no geometry means a straight segment.
model::Corridor corridor(std::string id, std::string from, std::string to, double width_m,
                         std::vector<model::Vec2> geometry = {}) {
  model::Corridor c;
  c.id = std::move(id);
  c.from = std::move(from);
  c.to = std::move(to);
  c.width = width_m;
  c.geometry = std::move(geometry);
  return c;
}

int main(int argc, char**) {
  if (argc > 1) {
    std::fprintf(stderr, "usage: example_build_graph (takes no arguments)\n");
    return 2;
  }
  try {
    model::Graph graph;
    graph.name = "T-shaped hallway";
    // Positions in metres, x east, y north.
    model::add_node(graph, {"entrance", "Entrance", {0.0, 0.0}, "0"});
    model::add_node(graph, {"tee", std::nullopt, {0.0, 20.0}, "0"});
    model::add_node(graph, {"west", std::nullopt, {-15.0, 20.0}, "0"});
    model::add_node(graph, {"east", std::nullopt, {12.0, 26.0}, "0"});
    model::add_node(graph, {"room", "Seminar room", {-15.0, 28.0}, "0"});

    // An empty id is replaced by "<from>-<to>": this one becomes "entrance-tee".
    model::add_corridor(graph, corridor("", "entrance", "tee", 2.5));
    model::add_corridor(graph, corridor("west-wing", "tee", "west", 2.0));
    // A bent corridor: the polyline runs from `from` to `to`, end points included.
    model::add_corridor(graph, corridor("east-wing", "tee", "east", 2.0, {{0.0, 20.0}, {6.0, 20.0}, {12.0, 26.0}}));
    // A dead end: a robot leaves the room only by turning round (turn-junction west>room>west).
    model::add_corridor(graph, corridor("door", "west", "room", 1.0));

    const model::Topology topology(graph);
    std::printf("%s: %zu nodes, %zu directed corridors, %zu junctions, %zu turn-junctions\n", graph.name.c_str(),
                topology.node_count(), topology.corridors().size(), topology.junction_count(),
                topology.turn_junction_count());
    for (model::JunctionIndex j = 0; j < topology.junctions().size(); ++j) {
      const model::Junction& junction = topology.junction(j);
      std::printf("  %-22s %8.1f deg  then %5.1f m%s\n", topology.junction_label(j).c_str(), junction.angle_deg,
                  junction.out_length, junction.turn ? "  (turn-junction)" : "");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_build_graph: %s\n", e.what());
    return 1;
  }
}
