#pragma once
// What the `incremental` search keeps between searches (in the workspace: SearchWorkspace::kept):
// its labels, the robot's overlay, its settings (IncrementalSettings) and diagnostics.
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "core/detail/huge_pages.hpp"
#include "core/detail/search_state.hpp"
#include "core/types.hpp"
#include "variants/search/incremental_settings.hpp"

namespace strm::variants {

namespace engine {

using core::ProductVertex;
using core::VertexId;
using core::detail::HugePageAllocator;
using core::detail::QuaternaryHeap;

/// Goal-rooted backward labels over the regular roadmap vertices' product vertices that the
/// `incremental` search keeps between searches (incremental_engine.hpp), valid for one (roadmap,
/// view, landmark epoch, goal).
struct IncrementalLabels {
  // What the labels are for; any change resets them.
  const void* graph = nullptr;
  std::string_view view;
  std::uint32_t epoch = 0;
  /// Roadmap::validityEpoch the labels were built under. One epoch behind, they are repaired
  /// from the update's changed edges (IncrementalRun::repairValidity); further behind, reset.
  std::uint32_t validity = 0;
  std::optional<VertexId> goal;
  int states = 0;
  bool valid = false;
  std::size_t known_vertices = 0;  ///< regular vertices whose product vertices are labelled
  std::vector<double, HugePageAllocator<double>> dist;  ///< distance to the goal set; +inf = none
  /// Next product vertex towards the goal.
  std::vector<ProductVertex, HugePageAllocator<ProductVertex>> next;
  std::vector<ProductVertex> touched;
  QuaternaryHeap heap;  ///< vertices whose label fell since they were last scanned
  /// Vertices whose labels a moved obstacle broke, keyed by their old label (a lower bound of
  /// the new one), to relabel from their out-arcs when the scan reaches it (repairValidity).
  QuaternaryHeap deferred;
  /// After a reset the labels are rebuilt over several searches, a budget of arc relaxations
  /// each, while a from-scratch bidirectional search answers; false once they cover the start.
  bool building = false;
  std::uint64_t scratch_relaxed = 0;  ///< arcs the last from-scratch answer relaxed (0: none yet)
};

/// What the `incremental` search keeps between searches: two sets of labels, one for a given goal
/// vertex and one for "any vertex at the last step", so that a planner that asks for both in one
/// cycle (the best final vertex, then any, when the best is out of reach) keeps both rather than
/// resetting each for the other; a per-search overlay for the robot's temporary vertex, cleared
/// after every search; the rebuild's settings (IncrementalSettings), and diagnostics over both
/// sets.
struct IncrementalState : IncrementalSettings {
  IncrementalLabels given;  ///< for queries with a goal vertex
  IncrementalLabels any;    ///< for queries without (any vertex at the last step)
  IncrementalLabels& labelsFor(const std::optional<VertexId>& goal) { return goal ? given : any; }
  // Overlay: labels lowered through the robot's temporary vertex in this search only.
  std::vector<double, HugePageAllocator<double>> odist;
  std::vector<ProductVertex, HugePageAllocator<ProductVertex>> onext;
  std::vector<ProductVertex> otouched;
  QuaternaryHeap oheap;
  std::uint64_t resets = 0;    ///< times either set of labels was rebuilt (diagnostics)
  std::uint64_t repairs = 0;   ///< times a set was repaired after moving obstacles (diagnostics)
  std::uint64_t repaired = 0;  ///< labels those repairs dropped as no longer exact (diagnostics)
  /// repairValidity's scratch: a state per product vertex, a flag per roadmap vertex.
  std::vector<std::uint8_t> mark, flag;
  std::vector<ProductVertex> stack;
  /// The cost epoch (of `batch_graph`) under which a search last decided whether to fill the cost
  /// cache in one batch (batch_share, fillCostsIfFar): once per epoch, so the other set's reset
  /// under the same costs does not fill it again.
  const void* batch_graph = nullptr;
  std::uint32_t batch_epoch = 0;
  /// Arcs relaxed by the last from-scratch answer under new costs (a reset's or a volatile
  /// search's).
  std::uint64_t reset_relaxed = 0;
  std::uint64_t batches = 0;  ///< batch fills so far (diagnostics)
  /// Searches answered from scratch alone because the costs change every cycle
  /// (SearchQuery::costs_volatile; diagnostics).
  std::uint64_t volatile_searches = 0;
  std::uint64_t rebuild_work = 0;  ///< the last search's rebuild work (diagnostics)
  std::uint64_t from_scratch = 0;  ///< searches answered from scratch while rebuilding
};

}  // namespace engine

}  // namespace strm::variants
