#pragma once
// The `incremental` search's settings (variants/search/incremental.hpp), which the planner takes
// from PlannerSettings::incremental; each is a trial parameter (experiments/params.cpp), and its
// default is the one written here.
#include <cstdint>

namespace strm::variants {

/// The `incremental` search's tunables (each a trial parameter: experiments/params.cpp).
struct IncrementalSettings {
  /// Rebuild work per search while rebuilding, in arcs relaxed plus evaluation_weight per cost
  /// evaluated; the reset search itself (answered from scratch) rebuilds nothing.
  std::uint64_t rebuild_budget = 200000;
  /// After the reset search (whose from-scratch answer evaluates the new epoch's costs), the
  /// budget is at least this share of the last from-scratch answer's arc relaxations: with most
  /// costs cached by then, the rebuild ends in fewer searches, each of which pays for a
  /// from-scratch answer. A larger share relaxes fewer arcs in all after a jump but makes the
  /// largest of those cycles larger (docs/history.md, 2026-12-17).
  double rebuild_share = 0.2;
  /// ... but at most this much work per search (0: no cap). None by default: a fixed cap makes a
  /// rebuild of R arcs take R / cap searches, each also answered from scratch, so on large
  /// roadmaps the labels never catch up (BM_ReplanCycleBySize: with a cap, `fast` answers every
  /// cycle from scratch on large roadmaps). The share alone ends a rebuild in a few searches at
  /// any size.
  std::uint64_t rebuild_cap = 0;
  /// A cost evaluation counted as this many arc relaxations in the rebuild's work. 0: the work is
  /// the arcs relaxed. Counting evaluations (each costs several arc relaxations' time) spends the
  /// budget sooner, so the rebuild takes more searches, each answered from scratch too; on
  /// Baxter, whose bowl moves often, it then rarely covers the start before the next move, and
  /// both tasks relax more arcs in all (docs/history.md, 2026-12-18).
  double evaluation_weight = 0.0;
  /// On a reset with new costs (the first search, a landmark move), the whole cost cache is
  /// filled at once on both threads (CostedRoadmap::evaluateAll) before the from-scratch answer,
  /// if the last from-scratch answer relaxed at least this many arcs per cost entry (always on
  /// the first search). A batch computes every entry in a few ns, a lazy search only the entries it
  /// reaches but at tens of ns each (a miss on the entry and on the edge's moments). The
  /// threshold sits below what reset answers reach on both tasks' development seeds before a
  /// landmark move, with a margin; a landmark moving every cycle keeps the lazy path where its
  /// searches stay local. The fill shortens the first cycle and the cycle after a landmark
  /// move on both tasks (docs/history.md, 2026-12-18). 0: never (every cost lazily, as the
  /// paper).
  double batch_share = 0.03;
  /// The same for a search answered from scratch alone because the costs change every cycle
  /// (SearchQuery::costs_volatile). Higher than batch_share: such a search is often of middle
  /// size, and on the development seeds a batch paid only above about 0.045 arcs per entry on
  /// Baxter and 0.1-0.14 on nav2d (docs/history.md, 2026-12-25). 0: every cost lazily.
  double volatile_batch_share = 0.12;
};

}  // namespace strm::variants
