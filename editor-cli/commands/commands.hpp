#pragma once
// Every subcommand of `routegraph`, one file each in this directory. main() registers them in
// the order listed here (which is also the order of `routegraph --help`).
#include "common.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli {

// reading and checking
Registration register_info(CLI::App& app, const Context& context);
Registration register_validate(CLI::App& app, const Context& context);
/// The `validate --json` document of a report on `graph` (also `routegraph edit`'s GET /api/validation).
Json validation_json(const model::Graph& graph, const validation::Report& report);
Registration register_junctions(CLI::App& app, const Context& context);
Registration register_localizability(CLI::App& app, const Context& context);
// formats
Registration register_convert(CLI::App& app, const Context& context);
Registration register_export(CLI::App& app, const Context& context);
// editing
Registration register_add_node(CLI::App& app, const Context& context);
Registration register_add_corridor(CLI::App& app, const Context& context);
Registration register_remove(CLI::App& app, const Context& context);
Registration register_move_node(CLI::App& app, const Context& context);
Registration register_rename(CLI::App& app, const Context& context);
Registration register_set(CLI::App& app, const Context& context);
Registration register_split(CLI::App& app, const Context& context);
Registration register_merge_nodes(CLI::App& app, const Context& context);
// importing
Registration register_import(CLI::App& app, const Context& context);
// localization
Registration register_localize(CLI::App& app, const Context& context);
Registration register_simulate(CLI::App& app, const Context& context);
Registration register_check(CLI::App& app, const Context& context);
Registration register_degrade(CLI::App& app, const Context& context);
Registration register_integrate(CLI::App& app, const Context& context);
Registration register_check_integration(CLI::App& app, const Context& context);
Registration register_route(CLI::App& app, const Context& context);  // route assistant: route, assist
Registration register_assist(CLI::App& app, const Context& context);
Registration register_edit(CLI::App& app, const Context& context);

}  // namespace routegraph::cli
