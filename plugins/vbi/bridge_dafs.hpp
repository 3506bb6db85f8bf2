#pragma once
// Dynamic amplification factors of every recorded bridge response a static load produces:
// displacements and rotations (node_history of displacement), reactions (reaction_history) and
// element end forces (element_forces). Each channel has its own quasi-static crawl: the same
// channel read from the static solutions of the vehicles crawling along their paths over the
// peak window, and the DAF is the dynamic peak of the static peak's sign over the static peak.

#include <memory>
#include <vector>

#include "io/deck.hpp"
#include "io/recorders.hpp"
#include "plugins/vbi/static_crawls.hpp"
#include "plugins/vbi/vbi_results.hpp"

namespace trestle::vbi {

// recorders: make_recorders(deck, ...), in deck order, after the run (their peaks over `window`).
// crawls: a study's shared crawls (the same values, computed once), or none; matrices: the
// study case's K, for the crawl's key (none: assembled for it).
std::vector<RunSummary::Daf> bridge_dafs(const Deck& deck, const DofMap& map, const VbiProblem& problem,
                                         const std::vector<std::unique_ptr<HistoryRecorder>>& recorders,
                                         std::pair<double, double> window, StaticCrawls* crawls = nullptr,
                                         AssembledMatrices* matrices = nullptr);

// Whether a deck recorder's channels have a static counterpart (and so a DAF).
bool has_static_counterpart(const RecorderSpec& r);

}  // namespace trestle::vbi
