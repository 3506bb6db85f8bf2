#pragma once
// The DAF's static crawls a study's cases share. A crawl by position (crawl_distances()) of the
// same vehicle on the same bridge over the same distances is the same at every speed and on
// every road, so each distinct one is computed once per process and its peaks handed to the
// other cases. Sameness is decided on what determines the peaks, exactly: the bridge's K, the
// wheel loads' equations and values at each crawl position and between them, the channels'
// equations, the distances and the number of samples. The peaks are a function of those alone,
// so a case gets the same values whichever case (or thread) computed them first, and the same
// as `trestle run` of that case alone. Only node displacement channels are keyed (they read u
// alone); a crawl of reactions or element forces is not shared.

#include <algorithm>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "core/assembled_matrices.hpp"
#include "io/deck.hpp"
#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

struct CrawlKey {
  SparseMatrix K;
  std::vector<int> channel_eqs;
  std::vector<std::vector<int>> load_eqs;  // at each position the key samples
  std::vector<std::vector<double>> load_values;
  double d0 = 0, d1 = 0;
  int samples = 0;
  bool operator==(const CrawlKey& o) const;
};

// The key of the crawl of `recorders` (the deck's, those with a static counterpart) over
// `window`, or nullopt when it is not shared: not by position, or a channel other than a node
// displacement. K is read from `matrices` (of the crawl's model and map).
std::optional<CrawlKey> crawl_key(AssembledMatrices& matrices, const VbiProblem& problem,
                                  const std::vector<const RecorderSpec*>& recorders, std::pair<double, double> window,
                                  int samples);

class StaticCrawls {
 public:
  // The peaks of the crawl `key` names: a known one's, or compute()'s (then kept).
  std::vector<double> peaks(CrawlKey&& key, const std::function<std::vector<double>()>& compute);

 private:
  std::mutex lock_;
  std::vector<std::pair<CrawlKey, std::vector<double>>> known_;
};

}  // namespace trestle::vbi
