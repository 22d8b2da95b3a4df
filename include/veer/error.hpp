#pragma once

#include <stdexcept>
#include <string>

namespace veer {

/// Thrown by set-up code (files, parameters, models) when input is invalid. The message names the
/// source (file, field or element) and the problem, e.g. "scene.yaml: field 'start': 6 values, need 7".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace veer
