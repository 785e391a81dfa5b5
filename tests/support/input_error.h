// Test support: the message of the InputError that an action throws.
#ifndef DIRTREL_TESTS_SUPPORT_INPUT_ERROR_H_
#define DIRTREL_TESTS_SUPPORT_INPUT_ERROR_H_

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "solver/error.h"

namespace dirtrel {
namespace testing {

// The message of the InputError that `action` throws; a test failure if it throws nothing.
inline std::string InputErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

}  // namespace testing
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_INPUT_ERROR_H_
