#pragma once
// The text of the InputError a piece of code throws, for tests of load-time messages.

#include <string>

#include "core/error.h"

namespace evoball {

/// "file:line: key 'k': message" of the InputError fn throws, or "no error".
template <class Fn>
std::string InputErrorText(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace evoball
