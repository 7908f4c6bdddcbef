#pragma once
// Internal: the per-format readers behind read_drive().
#include "line_source.hpp"
#include "routegraph/drives/reader.hpp"

namespace routegraph::drives::detail {

/// Reads a CARMEN log (format notes in reader.hpp). Samples may be empty.
Drive read_carmen(LineSource& lines, const ReadOptions& options);
/// Reads the CSV drive format (notes in reader.hpp). Samples may be empty.
Drive read_csv(LineSource& lines, const ReadOptions& options);

}  // namespace routegraph::drives::detail
