#include "plugins/vbi/static_crawls.hpp"

#include "plugins/vbi/static_responses.hpp"

namespace trestle::vbi {

bool CrawlKey::operator==(const CrawlKey& o) const {
  return d0 == o.d0 && d1 == o.d1 && samples == o.samples && channel_eqs == o.channel_eqs && load_eqs == o.load_eqs &&
         load_values == o.load_values && identical(K, o.K);
}

std::optional<CrawlKey> crawl_key(AssembledMatrices& matrices, const VbiProblem& problem,
                                  const std::vector<const RecorderSpec*>& recorders, std::pair<double, double> window,
                                  int samples) {
  const Model& model = matrices.model();
  const DofMap& map = matrices.map();
  CrawlKey key;
  for (const RecorderSpec* r : recorders) {
    if (r->type != RecorderType::node_history || r->quantity != RecordedQuantity::displacement) return std::nullopt;
    for (Dof d : r->dofs) key.channel_eqs.push_back(map.equation(r->node, d));
  }
  const auto distances = crawl_distances(model, map, problem, window);
  if (!distances) return std::nullopt;
  key.d0 = distances->first, key.d1 = distances->second, key.samples = samples;
  // The loads (free equations and values: all a displacement reads) at the crawl's positions and
  // half-way between them, where the golden-section search goes.
  SparseLoad load;
  const int n = 2 * std::max(samples, 2) - 1;
  for (int j = 0; j < n; ++j) {
    const double d = key.d0 + (key.d1 - key.d0) * j / (n - 1);
    load.clear();
    add_static_wheel_loads(map, problem, [d](std::size_t) { return d; }, load);
    key.load_eqs.push_back(load.free_eq);
    key.load_values.push_back(load.free_value);
  }
  key.K = matrices.full(MatrixKind::stiffness);
  return key;
}

std::vector<double> StaticCrawls::peaks(CrawlKey&& key, const std::function<std::vector<double>()>& compute) {
  {
    const std::lock_guard<std::mutex> hold(lock_);
    for (const auto& [k, v] : known_)
      if (k == key) return v;
  }
  // Computed outside the lock: two threads may compute the same crawl at once, and get the
  // same peaks (a function of the key alone); the first one kept serves the cases after.
  std::vector<double> v = compute();
  const std::lock_guard<std::mutex> hold(lock_);
  for (const auto& [k, known] : known_)
    if (k == key) return known;
  known_.emplace_back(std::move(key), v);
  return v;
}

}  // namespace trestle::vbi
