// Importing through the registry: one call turns an input of any kind (here OpenStreetMap XML)
// into a route graph and its report, with options set in code as on the command line
// (`routegraph import osm IN -o OUT --snap 1`). The kinds and their options are listed too.
//
// Usage: example_import_osm [FILE.osm]   (default: the small campus extract of the CLI tests,
//        compiled in as ROUTEGRAPH_EXAMPLE_OSM). Exit 0, or 1 if the file cannot be imported.
#include <cstdio>
#include <exception>

#include "routegraph/importers/registry/registry.hpp"

using namespace routegraph;

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: example_import_osm [FILE.osm]\n");
    return 2;
  }
  try {
    // Every kind, with the options it reads and their defaults.
    for (const importers::Importer& importer : importers::importers()) {
      std::printf("%-10s %s\n", importer.name.c_str(), importer.summary.c_str());
      for (const importers::OptionSpec& option : importer.options) {
        const std::string def = importers::default_text(option);
        std::printf("             %-22s %s\n", option.name.c_str(), def.empty() ? "" : ("default " + def).c_str());
      }
    }
    importers::ImportOptions options;      // the defaults of every kind
    options.build.snap_tolerance_m = 1.0;  // as --snap 1
    const importers::ImportResult result =
        importers::import_file("osm", argc == 2 ? argv[1] : ROUTEGRAPH_EXAMPLE_OSM, options);
    std::printf("\ngraph '%s': %zu nodes, %zu corridors, geo-referenced: %s\n", result.graph.name.c_str(),
                result.graph.nodes.size(), result.graph.corridors.size(), result.graph.origin ? "yes" : "no");
    std::printf("report: %s\n", result.report.dump().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_import_osm: %s\n", e.what());
    return 1;
  }
}
