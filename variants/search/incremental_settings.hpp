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
  /// from-scratch answer. nav2d fast, development seeds 1-3, fixed clock: the arcs relaxed in the
  /// 300 cycles after the beacon's jump fell from 205/219/41 M to 88/81/38 M; the largest of
  /// those cycles grew from 5.3/5.8/4.1 M arcs to 6.1/7.0/4.6 M (0.5: 7.7/10.0/5.9 M).
  double rebuild_share = 0.2;
  /// ... but at most this much work per search (0: no cap). None by default: a fixed cap makes a
  /// rebuild of R arcs take R / cap searches, each also answered from scratch, so on large roadmaps
  /// the labels never caught up (BM_ReplanCycleBySize, `fast` with a cap of 1 M: answered from
  /// scratch in every timed cycle from 10k vertices on, 1.8 s a cycle at 20k nav2d vertices against
  /// 38 ms without). The share alone ends a rebuild in a few searches at any size.
  std::uint64_t rebuild_cap = 0;
  /// A cost evaluation counted as this many arc relaxations in the rebuild's work. 0: the work is
  /// the arcs relaxed. Counting evaluations (4, ~290 ns each against ~55 ns per arc on nav2d)
  /// spends the budget sooner, so the rebuild takes more searches, each answered from scratch too;
  /// on Baxter, whose bowl moves in about half the cycles, it rarely covered the start before the
  /// next move. `fast`, fixed clock, development seeds 1-6, 4 against 0: Baxter (5 ms period)
  /// relaxed 382 M arcs against 301 M, 6.6% against 4.7% of cycles over 500 k arcs, p95 cycle
  /// 17.8 against 7.9 ms; nav2d (1 ms) 5143 M against 4601 M arcs, its largest cycle the same
  /// (the beacon's jump, 248 and 245 ms), its cycles over 100 ms 76 against 54.
  double evaluation_weight = 0.0;
  /// On a reset with new costs (the first search, a landmark move), the whole cost cache is
  /// filled at once on both threads (CostedRoadmap::evaluateAll) before the from-scratch answer,
  /// if the last reset's answer relaxed at least this many arcs per cost entry (always on the
  /// first search). A batch computes every entry in a few ns, a lazy search only the entries it
  /// reaches but at tens of ns each (a miss on the entry and on the edge's moments). Reset
  /// answers relaxed 0.06-0.11 arcs per entry before nav2d's beacon jump and 0.25-0.34 before
  /// Baxter's bowl move (development seeds; 0.03 leaves a margin); a landmark moving every cycle
  /// keeps the lazy path only where its searches stay local (BM_ReplanCycle's reach ~0.4 and
  /// fill every cycle). Development seeds, fixed clock, 0 against 0.03: nav2d (1-6) jump cycle
  /// 97-187 ms against 74-125 ms, first cycle 55-73 against 43-60 ms; Baxter (1-2) first cycle
  /// 170/151 against 129/121 ms, its bowl's move 67/68 against 37/41 ms. 0: never (every cost
  /// lazily, as the paper).
  double batch_share = 0.03;
};

}  // namespace strm::variants
