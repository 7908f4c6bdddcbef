#pragma once
// The edits of `POST /api/edit`: {"op": NAME, ...} with the arguments of the CLI command NAME,
// keyed by its option names without dashes (positionals by their lower-case names), applied
// through the same model/edit functions as the CLI. See docs/editor.md for the table.
#include <string>

#include "common.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::cli::web {

/// Applies `edit` to `graph`. Throws EditError (session.hpp) for a malformed request (unknown
/// op or key, missing or mistyped argument, bad value) and the model's ContractError for an
/// edit it refuses; either way `graph` is unchanged. Returns a one-line summary.
std::string apply_edit(model::Graph& graph, const Json& edit);

}  // namespace routegraph::cli::web
