#pragma once
// The state of one `routegraph edit` run: the graph being edited, its undo and redo history,
// the validation of the current graph, and the recovery file that keeps unsaved edits.
// Not thread-safe: the server serialises requests to it (server.cpp).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli::web {

/// An edit the session refused: the message goes back to the client (HTTP 422), the graph is
/// unchanged.
class EditError : public routegraph::Error {
 public:
  using Error::Error;
};

class EditSession {
 public:
  /// Reads GRAPH (throws InputError). A recovery file left by an earlier run is only noted
  /// (has_recovery); restore_recovery() takes it.
  explicit EditSession(std::filesystem::path graph_path);

  const model::Graph& graph() const { return graph_; }
  const std::filesystem::path& path() const { return path_; }
  /// GRAPH's recovery file: "<stem>.recovery.rgx" beside it (native format whatever GRAPH is).
  const std::filesystem::path& recovery_path() const { return recovery_path_; }

  /// Applies one API edit ({"op": ..., arguments}, edit_ops.cpp) through model/edit; on
  /// success pushes the previous graph on the undo stack, clears redo, revalidates and writes
  /// the recovery file. Throws EditError (graph unchanged) for a bad or refused edit.
  void apply(const Json& edit);
  /// Steps back / forward in the history; false if there is nothing to undo / redo.
  bool undo();
  bool redo();
  std::size_t undo_depth() const { return undo_.size(); }
  std::size_t redo_depth() const { return redo_.size(); }

  /// The `validate --json` document of the current graph (made on the first call after a change).
  const Json& validation() const;
  std::size_t errors() const { return report_.errors; }
  std::size_t warnings() const { return report_.warnings; }
  /// Milliseconds the last validation (validation::validate) took, and the making of its JSON
  /// document (0 until asked for); reported by GET /api/session.
  double validation_ms() const { return validation_ms_; }
  double validation_cpu_ms() const { return validation_cpu_ms_; }  ///< its CPU time (this thread)
  double document_ms() const { return document_ms_; }

  /// True while the graph differs from GRAPH as last read or saved.
  bool dirty() const { return dirty_; }
  /// Writes GRAPH atomically (core/io) and removes the recovery file. The caller checks the
  /// error-level gate first.
  void save();

  /// A recovery file from an earlier run exists and has not been restored or discarded.
  bool has_recovery() const { return recovery_offered_; }
  /// Replaces the graph with the recovery file's (an undoable edit). Throws EditError if none.
  void restore_recovery();
  /// Deletes the recovery file of an earlier run.
  void discard_recovery();

 private:
  void changed(model::Graph previous);
  bool step(std::vector<model::Graph>& from, std::vector<model::Graph>& to);
  void revalidate();
  void write_recovery() const;

  std::filesystem::path path_, recovery_path_;
  model::Graph graph_;
  std::vector<model::Graph> undo_, redo_;
  validation::Report report_;
  mutable std::optional<Json> document_;
  double validation_ms_ = 0.0, validation_cpu_ms_ = 0.0;
  mutable double document_ms_ = 0.0;
  bool dirty_ = false;
  bool recovery_offered_ = false;
};

}  // namespace routegraph::cli::web
