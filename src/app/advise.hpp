// SPDX-License-Identifier: MIT
// `bagnold advise SCENE --tolerance 0.05`: how soft may the particles be, and how long the step,
// for each observable of this scene. Two sources: the integration of one binary collision at the
// scene's own contact law over a range of steps (computed here, in milliseconds), and a
// speed-accuracy table measured by a campaign (postproc/speed_accuracy.py: cost and deviation
// from the hard-particle limit of each observable across k_n and dt_factor). The table shipped
// is the default chute's (tests/regression/speed_accuracy/); --table reads another.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "bagnold/config/scene.hpp"

namespace bagnold::app {

struct SpeedAccuracyTable {
  std::string source;                         // file name, for messages
  std::map<std::string, std::string> about;   // the '# key: value' provenance lines
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;                     // each row's line in the file

  // Column index; throws InputError naming the file if the table lacks it.
  std::size_t column(const std::string& name) const;
  double number(std::size_t row, const std::string& name) const;
};

// Parses the CSV; bad input throws InputError("FILE:LINE: ...").
SpeedAccuracyTable parse_speed_accuracy(const std::string& text, const std::string& source);
SpeedAccuracyTable read_speed_accuracy(const std::string& path);  // "" = the shipped table

void advise(const config::Scene& scene, const SpeedAccuracyTable& table, double tolerance, std::ostream& out);

}  // namespace bagnold::app
