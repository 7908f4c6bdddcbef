#include "web/session.hpp"

#include <chrono>
#include <ctime>
#include <system_error>

#include "commands/commands.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/validation/validate.hpp"
#include "web/edit_ops.hpp"

namespace routegraph::cli::web {
namespace {

// Graph snapshots kept for undo: each is a full copy (a few MB for a 5,000-node campus).
constexpr std::size_t kMaxHistory = 100;

std::filesystem::path recovery_path_for(const std::filesystem::path& graph) {
  std::filesystem::path recovery = graph;
  recovery.replace_filename(graph.stem().string() + ".recovery.rgx");
  return recovery;
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// CPU time of this thread: what the validation costs whatever else the machine is doing.
double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec * 1e3 + now.tv_nsec / 1e6;
}

}  // namespace

EditSession::EditSession(std::filesystem::path graph_path)
    : path_(std::move(graph_path)), recovery_path_(recovery_path_for(path_)), graph_(load_graph(path_.string())) {
  std::error_code ignored;
  recovery_offered_ = std::filesystem::exists(recovery_path_, ignored);
  revalidate();
}

void EditSession::apply(const Json& edit) {
  model::Graph edited = graph_;
  try {
    apply_edit(edited, edit);
  } catch (const EditError&) {
    throw;
  } catch (const routegraph::Error& e) {  // the model's ContractError, a UsageError of a value
    throw EditError(e.what());
  }
  std::swap(graph_, edited);
  changed(std::move(edited));
}

void EditSession::changed(model::Graph previous) {
  undo_.push_back(std::move(previous));
  if (undo_.size() > kMaxHistory) undo_.erase(undo_.begin());
  redo_.clear();
  dirty_ = true;
  revalidate();
  write_recovery();
}

bool EditSession::undo() { return step(undo_, redo_); }
bool EditSession::redo() { return step(redo_, undo_); }

// Moves the current graph onto `to` and takes the last of `from`.
bool EditSession::step(std::vector<model::Graph>& from, std::vector<model::Graph>& to) {
  if (from.empty()) return false;
  to.push_back(std::move(graph_));
  graph_ = std::move(from.back());
  from.pop_back();
  dirty_ = true;
  revalidate();
  write_recovery();
  return true;
}

void EditSession::revalidate() {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_ms();
  report_ = validation::validate(graph_);
  validation_ms_ = milliseconds_since(start);
  validation_cpu_ms_ = thread_cpu_ms() - cpu_start;
  document_.reset();
  document_ms_ = 0.0;
}

const Json& EditSession::validation() const {
  if (!document_) {
    const auto start = std::chrono::steady_clock::now();
    document_ = validation_json(graph_, report_);
    document_ms_ = milliseconds_since(start);
  }
  return *document_;
}

void EditSession::save() {
  io::write_graph(graph_, path_);
  dirty_ = false;
  discard_recovery();
}

// Written after every change, so that a crash or Ctrl-C loses nothing; removed on save.
void EditSession::write_recovery() const {
  if (recovery_offered_) return;  // never overwrite an earlier run's edits before the user chose
  io::write_graph(graph_, recovery_path_);
}

void EditSession::restore_recovery() {
  if (!recovery_offered_) throw EditError("no recovery file to restore");
  model::Graph recovered = io::read_graph(recovery_path_);
  recovery_offered_ = false;
  std::swap(graph_, recovered);
  changed(std::move(recovered));
}

void EditSession::discard_recovery() {
  recovery_offered_ = false;
  std::error_code ignored;
  std::filesystem::remove(recovery_path_, ignored);
}

}  // namespace routegraph::cli::web
