// routegraph: command-line tool to inspect, check, convert and edit route graphs.
// Exit codes: 0 ok, 1 issues found or the run failed, 2 usage (docs/man/routegraph.md).
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "commands/commands.hpp"
#include "common.hpp"

namespace {

// Errors are one line on stderr whatever the message holds, so scripts can rely on it.
int fail(int code, std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  std::cerr << "routegraph: error: " << message << '\n';
  return code;
}

// A command is one process that makes and drops large arrays many times (a belief per corner,
// the builder's staged graphs). glibc gives blocks above its mmap threshold back to the kernel
// when they are freed, and the next one page-faults afresh: at 10^6 junctions that was a fifth
// of `import osm`'s and of corner matching's time, and what made them grow faster than N log N.
// Freed memory stays in the process instead (peak RSS 8-15 % higher there; docs/performance.md).
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace routegraph::cli;
  keep_freed_memory();
  CLI::App app{"Inspect, check, convert and edit route graphs (topological-metric maps of buildings).",
               "routegraph"};
  app.set_version_flag("--version", std::string("routegraph ") + ROUTEGRAPH_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the command

  Context context;
  app.add_flag("-q,--quiet", context.quiet, "print only data and errors, no progress chatter");

  const std::vector<Registration> commands = {
      register_info(app, context),       register_validate(app, context),
      register_junctions(app, context),  register_localizability(app, context), register_convert(app, context),
      register_export(app, context),     register_add_node(app, context),
      register_add_corridor(app, context), register_remove(app, context),
      register_move_node(app, context),  register_rename(app, context),
      register_set(app, context),        register_split(app, context),
      register_merge_nodes(app, context),
      register_import(app, context),
      register_localize(app, context),   register_simulate(app, context), register_check(app, context),
      register_degrade(app, context),     register_integrate(app, context), register_check_integration(app, context),
      register_route(app, context),       register_assist(app, context),
      register_edit(app, context),
  };
  // After the commands, so that they do not inherit it.
  app.footer("Exit codes: 0 ok, 1 issues found or the run failed, 2 usage error.\n"
             "Run 'routegraph COMMAND --help' for a command's options.");

  // CLI11 would only say "a subcommand is required" for a misspelt command.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;  // the only global options are flags
    const bool known = std::any_of(commands.begin(), commands.end(),
                                   [&](const Registration& c) { return c.app->get_name() == word; });
    if (!known) return fail(kExitUsage, "unknown command '" + word + "' (see routegraph --help)");
    break;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return fail(kExitUsage, e.what());
  }

  try {
    for (const Registration& command : commands)
      if (command.app->parsed()) return command.run();
    return fail(kExitUsage, "no command given");
  } catch (const routegraph::UsageError& e) {
    return fail(kExitUsage, e.what());
  } catch (const std::exception& e) {  // routegraph::Error and everything else
    return fail(kExitFailure, e.what());
  }
}
