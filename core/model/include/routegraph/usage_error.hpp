#pragma once
// UsageError: a caller asked for something that makes no sense (a bad option value, an option
// of another kind, an unknown name). Libraries that read options throw it (importers/registry);
// the command-line tool exits with status 2 for it.
#include "routegraph/error.hpp"

namespace routegraph {

class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace routegraph
