// SPDX-License-Identifier: MIT
// A numerical failure the run detected (exit code 3): what happened, where, and what to change.
#pragma once
#include <stdexcept>
namespace bagnold::app {
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
}  // namespace bagnold::app
