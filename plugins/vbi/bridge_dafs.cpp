#include "plugins/vbi/bridge_dafs.hpp"

#include "plugins/vbi/static_responses.hpp"

namespace trestle::vbi {

bool has_static_counterpart(const RecorderSpec& r) {
  return r.type != RecorderType::node_history || r.quantity == RecordedQuantity::displacement;
}

std::vector<RunSummary::Daf> bridge_dafs(const Deck& deck, const DofMap& map, const VbiProblem& problem,
                                         const std::vector<std::unique_ptr<HistoryRecorder>>& recorders,
                                         std::pair<double, double> window, StaticCrawls* crawls,
                                         AssembledMatrices* matrices) {
  std::vector<ChannelValue> channels;
  std::vector<const RecorderSpec*> specs;
  std::vector<std::pair<const HistoryRecorder*, std::size_t>> where;
  for (std::size_t i = 0; i < deck.recorders.size(); ++i) {
    if (!has_static_counterpart(deck.recorders[i])) continue;
    const HistoryRecorder& h = *recorders[i];
    specs.push_back(&deck.recorders[i]);
    for (std::size_t k = 0; k < h.channels().size(); ++k) {
      channels.push_back(h.channels()[k].value);
      where.emplace_back(&h, k);
    }
  }
  std::vector<RunSummary::Daf> out;
  if (channels.empty()) return out;
  const int samples = problem.coupling.static_samples;
  auto crawl = [&] { return crawl_static_peaks(*deck.model, map, problem, window, samples, channels); };
  std::optional<CrawlKey> key;
  if (crawls) {
    AssembledMatrices own(*deck.model, map);
    key = crawl_key(matrices ? *matrices : own, problem, specs, window, samples);
  }
  const std::vector<double> statics = key ? crawls->peaks(std::move(*key), crawl) : crawl();
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const auto& [h, k] = where[i];
    const Peak& p = h->peaks()[k];
    const double dynamic = statics[i] < 0 ? p.min : p.max;
    out.push_back({h->name() + ":" + h->channels()[k].name, h->channels()[k].unit, dynamic, statics[i]});
  }
  return out;
}

}  // namespace trestle::vbi
