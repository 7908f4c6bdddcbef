#include "routegraph/drives/incremental.hpp"

#include "readers.hpp"

namespace routegraph::drives {

IncrementalReader::IncrementalReader(std::string source, const ReadOptions& options)
    : source_(std::move(source)), options_(options) {
  empty_.source = source_;
  if (options_.format == DriveFormat::csv) parser_ = detail::make_csv_parser(source_, options_);
  if (options_.format == DriveFormat::carmen) parser_ = detail::make_carmen_parser(source_, options_, true);
}

IncrementalReader::~IncrementalReader() = default;

void IncrementalReader::add_line(std::string_view line, std::vector<Sample>& out) {
  ++line_number_;
  if (!parser_) {
    const std::string_view text = detail::trim(line);
    if (text.empty() || text.front() == '#') {
      waiting_.emplace_back(line);
      return;
    }
    parser_ = detail::looks_like_csv_header(text) ? detail::make_csv_parser(source_, options_)
                                                  : detail::make_carmen_parser(source_, options_, true);
    for (std::size_t i = 0; i < waiting_.size(); ++i) parser_->add_line(waiting_[i], static_cast<int>(i + 1), out);
    waiting_.clear();
  }
  parser_->add_line(line, line_number_, out);
}

void IncrementalReader::finish(std::vector<Sample>& out) {
  if (parser_) parser_->finish(out);
}

const Drive& IncrementalReader::statistics() const { return parser_ ? parser_->drive() : empty_; }

}  // namespace routegraph::drives
