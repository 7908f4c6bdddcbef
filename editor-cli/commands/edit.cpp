// routegraph edit GRAPH [--map MAP.yaml | --background IMAGE --extent X0,Y0,X1,Y1] [--trace TRACE.csv]
//                       [--port N] [--listen ADDRESS] [--no-browser]
// A local web editor over the graph (docs/editor.md): the server and the page are in ../web/.
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include "commands/commands.hpp"
#include "web/layers.hpp"
#include "web/server.hpp"
#include "web/session.hpp"

namespace routegraph::cli {
namespace {

struct EditOptions {
  std::string graph, map, background, extent, trace;
  std::string listen = "127.0.0.1";
  int port = 0;
  bool no_browser = false;
};

// xdg-open URL in the background, its output discarded; a machine without it just has no browser.
void open_browser(const std::string& url) {
  const pid_t child = fork();
  if (child != 0) return;  // the parent (or a failed fork: no browser)
  const int null = open("/dev/null", O_RDWR);
  if (null >= 0) {
    dup2(null, STDIN_FILENO);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
  }
  execlp("xdg-open", "xdg-open", url.c_str(), static_cast<char*>(nullptr));
  _exit(127);
}

web::Backdrop backdrop(const EditOptions& options) {
  if (!options.map.empty()) return web::occupancy_backdrop(options.map);
  if (options.background.empty()) return {};
  const auto fields = split_commas(options.extent);
  if (fields.size() != 4) throw UsageError("--extent: '" + options.extent + "' is not X0,Y0,X1,Y1");
  return web::image_backdrop(options.background, {parse_number(fields[0], "--extent"), parse_number(fields[1], "--extent")},
                             {parse_number(fields[2], "--extent"), parse_number(fields[3], "--extent")});
}

int run_edit(const EditOptions& options, const Context&) {
  web::load_server_module();  // a broken installation is said first, before any input is read
  web::ServerOptions server;
  server.listen = options.listen;
  server.port = options.port;
  server.backdrop = backdrop(options);  // usage errors and unreadable inputs before the server starts
  if (!options.trace.empty()) server.trace = web::read_trace(options.trace);
  web::EditSession session(options.graph);
  web::serve_from_module(session, server, [&](const std::string& url) {
    if (!options.no_browser) open_browser(url);
  });
  if (!options.no_browser) while (waitpid(-1, nullptr, WNOHANG) > 0) {}  // reap xdg-open
  return kExitOk;
}

}  // namespace

Registration register_edit(CLI::App& app, const Context& context) {
  return register_command<EditOptions>(
      app, context, "edit", "Edit a graph in the browser over its map, with live validation (local web server)",
      [](CLI::App& sub, EditOptions& o) {
        add_graph_argument(sub, o.graph);
        CLI::Option* map = sub.add_option("--map", o.map, "occupancy map (map_server YAML) shown under the graph");
        CLI::Option* background =
            sub.add_option("--background", o.background, "image (.png, .jpg, .gif, .webp, .svg) shown under the graph");
        CLI::Option* extent = sub.add_option("--extent", o.extent,
                                             "where the background lies: X0,Y0,X1,Y1 metres (lower left, upper right)");
        map->excludes(background);
        background->needs(extent);
        extent->needs(background);
        sub.add_option("--trace", o.trace, "localization trace CSV to replay (as `localize` writes; truth_x,truth_y "
                                           "columns shown as the truth)");
        sub.add_option("--port", o.port, "TCP port (default: any free port)")->check(CLI::Range(0, 65535));
        sub.add_option("--listen", o.listen, "address to listen on (default 127.0.0.1: this machine only)");
        sub.add_flag("--no-browser", o.no_browser, "do not open a browser, only print the address");
        sub.footer("Prints one line when ready: serving http://127.0.0.1:PORT/?token=TOKEN\n"
                   "Every request needs the token (?token= or Authorization: Bearer). Stop with Ctrl-C or\n"
                   "POST /api/quit; unsaved edits stay in GRAPH's .recovery.rgx beside it. API: docs/editor.md.");
      },
      run_edit);
}

}  // namespace routegraph::cli
