#pragma once
// The namespace the search policies' algorithms are written in: each policy's loop (dijkstra.hpp,
// bidijkstra.hpp, bidijkstra_par.hpp, detail/incremental_engine.hpp) is made of core's search
// step (labels, frontiers, the settle-and-relax scan: core/detail/search_step.hpp), whose names it
// uses unqualified.
#include "core/detail/search_step.hpp"
#include "core/search.hpp"

namespace strm::variants::engine {

using namespace core;
using namespace core::detail;

}  // namespace strm::variants::engine
