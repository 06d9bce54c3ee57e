// SPDX-License-Identifier: MIT
// Scenes built in code for tests: the defaults of DESIGN.md with the given contact, resolved
// through the same A6-A7 code path as a scene file.
#pragma once

#include <optional>

#include "bagnold/config/load.hpp"

namespace bagnold::test {

inline config::Scene linear_scene(double k_n, double e_n, std::optional<double> mu = 0.5,
                                  double dt_factor = 0.02) {
  config::Scene s;
  s.contact.law = config::LawKind::linear;
  s.contact.k_n = k_n;
  s.contact.e_n = e_n;
  s.contact.mu = mu;
  s.run.dt_factor = dt_factor;
  config::resolve(s);
  return s;
}

inline config::Scene hertz_scene(double k_n, double gamma_n, std::optional<double> mu = 0.5,
                                 double dt_factor = 0.02) {
  config::Scene s;
  s.contact.law = config::LawKind::hertz;
  s.contact.k_n = k_n;
  s.contact.gamma_n = gamma_n;
  s.contact.mu = mu;
  s.run.dt_factor = dt_factor;
  config::resolve(s);
  return s;
}

}  // namespace bagnold::test
