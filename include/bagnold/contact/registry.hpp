// SPDX-License-Identifier: MIT
// The one place where a run-time choice of contact law becomes a type. Every supported
// combination is named here once; `with_law` calls `fn(law)` with the concrete law so that the
// caller's force loop is compiled for it (no virtual call per pair).
#pragma once

#include <string>
#include <tuple>

#include "bagnold/config/scene.hpp"
#include "bagnold/contact/laws.hpp"

namespace bagnold::contact {

using LinearFrictionless = Law<Linear, Tangential::none>;
using LinearRough = Law<Linear, Tangential::spring>;      // tangential spring, no Coulomb cap
using LinearFrictional = Law<Linear, Tangential::coulomb>;
using HertzFrictionless = Law<Hertz, Tangential::none>;
using HertzRough = Law<Hertz, Tangential::spring>;
using HertzFrictional = Law<Hertz, Tangential::coulomb>;
// The same, for code compiled for all of them at once (the pair loop's kernels, dem/pair_loop.hpp).
using Laws = std::tuple<LinearFrictionless, LinearRough, LinearFrictional, HertzFrictionless, HertzRough,
                        HertzFrictional>;

// The tangential part a scene asks for: none when k_t = gamma_t = 0, capped when mu is given.
inline Tangential tangential_kind(const config::Scene& scene) {
  const auto& c = scene.contact;
  if (scene.resolved.k_t == 0.0 && c.gamma_t == 0.0) return Tangential::none;
  return c.mu ? Tangential::coulomb : Tangential::spring;
}

template <class L>
L make_law(const config::Scene& scene) {
  L law;
  law.normal = {scene.contact.k_n, scene.resolved.gamma_n};
  law.tangential = {scene.resolved.k_t, scene.contact.gamma_t, scene.contact.mu.value_or(0.0)};
  return law;
}

template <class Fn>
decltype(auto) with_law(const config::Scene& scene, Fn&& fn) {
  const bool hertz = scene.contact.law == config::LawKind::hertz;
  switch (tangential_kind(scene)) {
    case Tangential::none:
      return hertz ? fn(make_law<HertzFrictionless>(scene)) : fn(make_law<LinearFrictionless>(scene));
    case Tangential::spring:
      return hertz ? fn(make_law<HertzRough>(scene)) : fn(make_law<LinearRough>(scene));
    case Tangential::coulomb:
    default:
      return hertz ? fn(make_law<HertzFrictional>(scene)) : fn(make_law<LinearFrictional>(scene));
  }
}

inline std::string law_name(const config::Scene& scene) {
  std::string name = scene.contact.law == config::LawKind::hertz ? "hertz" : "linear";
  switch (tangential_kind(scene)) {
    case Tangential::none: return name + " (normal only)";
    case Tangential::spring: return name + " + tangential spring (no Coulomb cap)";
    case Tangential::coulomb: return name + " + tangential spring + Coulomb cap";
  }
  return name;
}

}  // namespace bagnold::contact
