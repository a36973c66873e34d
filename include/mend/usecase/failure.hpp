#pragma once
// Why a use case could not be carried out, said so that every front end can report it its own way: a
// request to change (usage: the front end names its own option), an input that could not be used (named by
// its file), or the repository the front end opened (it knows the file).
#include <mend/model/diagnostic.hpp>

#include <string>

namespace mend::usecase {

struct Failure {
  enum class Kind { usage, input, repository };
  Kind kind = Kind::input;
  std::string input;  // Kind::input: the file; may be empty
  model::Error error;
};

}  // namespace mend::usecase
