// Test support: the message of the InputError (solver/error.h) that a piece of code throws, and
// a test failure if it throws none.
//
//   const std::string message = InputErrorOf([&] { ParseProblemYaml(text, "inline.yaml"); });
#ifndef DIRTREL_TESTS_SUPPORT_INPUT_ERROR_H_
#define DIRTREL_TESTS_SUPPORT_INPUT_ERROR_H_

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "solver/error.h"

namespace dirtrel {
namespace testing_support {

inline std::string InputErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

}  // namespace testing_support
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_INPUT_ERROR_H_
