// SPDX-License-Identifier: MIT
// The METIS partitioner of partition.hpp (kept apart so that only its file includes <metis.h>).
#pragma once

#include <memory>

#include "bagnold/parallel/partition.hpp"

namespace bagnold::parallel {

std::unique_ptr<Partitioner> make_metis_partitioner(double lx, double column);

}  // namespace bagnold::parallel
