// The DAF's static crawl by position (one vehicle, a deck without loads of its own) and the
// crawls a study's cases share (plugins/vbi/static_crawls.hpp), on the seed lab crossing.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "plugins/vbi/bridge_dafs.hpp"
#include "plugins/vbi/static_crawls.hpp"
#include "plugins/vbi/static_responses.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using namespace trestle::vbi;

namespace {

const std::string lab = test::source_path("examples/seed-lab/lab-crossing.xml");

// The lab crossing with its speed, road and duration replaced.
Deck lab_deck(const std::string& speed, const std::string& road, const std::string& duration = "5.2") {
  std::ifstream in(lab);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    s.replace(at, from.size(), to);
  };
  replace("speed=\"1.0\"", "speed=\"" + speed + "\"");
  replace("<road id=\"floor\" type=\"smooth\"/>", road);
  replace("duration=\"4.5\"", "duration=\"" + duration + "\"");
  return read_deck_text(lab, s, test::with_vbi());
}

struct Crawl {
  Deck deck;
  DofMap map;
  const VbiProblem& problem;
  TransientSettings settings;
  int eq;
  explicit Crawl(Deck d)
      : deck(std::move(d)), map(*deck.model), problem(*deck.model->find_extension<VbiProblem>()),
        settings(transient_settings(deck, map, {})), eq(map.equation(deck.model->node_index("@1.5,0,0"), Dof::uz)) {}
  std::pair<double, double> window() const { return {settings.t0, settings.t0 + settings.dt * settings.n_steps}; }
  double peak() const {
    return crawl_static_peaks(*deck.model, map, problem, window(), problem.coupling.static_samples,
                              {[e = eq](const ResponseView& v) { return v.displacement(e); }})[0];
  }
};

const std::string rough_a = "<road id=\"floor\" type=\"iso8608\" class=\"A\" seed=\"7\"/>";

}  // namespace

TEST_CASE("the crawl by position finds the static peak of a dense grid of positions, at every speed") {
  const Crawl slow(lab_deck("0.75", "<road id=\"floor\" type=\"smooth\"/>"));
  const Crawl fast(lab_deck("1.25", rough_a));
  const auto d = crawl_distances(*slow.deck.model, slow.map, slow.problem, slow.window());
  REQUIRE(d);
  // Independent reference: the static midspan deflection at 35,001 evenly spaced positions of
  // the centre of mass over the passage (1e-4 m apart), the largest in magnitude.
  StaticResponses statics(*slow.deck.model, slow.map);
  SparseLoad load;
  double grid = 0;
  const int n = 35001;
  for (int j = 0; j < n; ++j) {
    const double x = d->first + (d->second - d->first) * j / (n - 1);
    load.clear();
    add_static_wheel_loads(slow.map, slow.problem, [x](std::size_t) { return x; }, load);
    const double u = statics.solve(load).displacement(slow.eq);
    if (std::abs(u) > std::abs(grid)) grid = u;
  }
  const double peak = slow.peak();
  CHECK(grid < 0);
  // The crawl's peak is at least the grid's, and above it by no more than the grid's
  // interpolation error (about (1e-4 / 0.5)^2 of the value near a smooth peak).
  CHECK(std::abs(peak) >= std::abs(grid) * (1 - 1e-15));
  CHECK(std::abs(peak / grid - 1) < 1e-7);
  // The speed and the road do not enter the static crawl: the same bits.
  CHECK(fast.peak() == peak);
}

TEST_CASE("a window that ends before the passage does crawls the part of it the vehicle reached") {
  // At 1 m/s from -0.5 m, 1.6 s of run ends with the centre of mass at 1.1 m: before midspan.
  const Crawl partial(lab_deck("1.0", rough_a, "1.6"));
  const auto d = crawl_distances(*partial.deck.model, partial.map, partial.problem, partial.window());
  REQUIRE(d);
  CHECK_THAT(d->second, Catch::Matchers::WithinRel(1.1, 1e-12));
  const Crawl whole(lab_deck("1.0", rough_a));
  CHECK(std::abs(partial.peak()) < std::abs(whole.peak()));
}

TEST_CASE("a study's cases share a crawl only when its key is the same, and get the same bits") {
  StaticCrawls crawls;
  auto dafs = [&](const Crawl& c, StaticCrawls* shared) {
    auto recorders = make_recorders(c.deck, c.map, {});
    return bridge_dafs(c.deck, c.map, c.problem, recorders, c.window(), shared);
  };
  const Crawl first(lab_deck("0.8", rough_a));
  const Crawl second(lab_deck("1.2", "<road id=\"floor\" type=\"iso8608\" class=\"A\" seed=\"8\"/>"));
  int computed = 0;
  auto count = [&](const Crawl& c) {
    AssembledMatrices matrices(*c.deck.model, c.map);
    auto key = crawl_key(matrices, c.problem, {&c.deck.recorders[0]}, c.window(), 400);
    REQUIRE(key);
    return crawls.peaks(std::move(*key), [&] { ++computed; return std::vector<double>{c.peak()}; })[0];
  };
  CHECK(count(first) == first.peak());
  CHECK(count(second) == second.peak());
  CHECK(computed == 1);  // the second case's crawl was the first's
  // The run that ends before the passage does crawls other distances: a crawl of its own.
  const Crawl early(lab_deck("1.0", rough_a, "1.6"));
  CHECK(count(early) == early.peak());
  CHECK(computed == 2);
  // Through bridge_dafs, shared or not, the same DAFs: the midspan's static peak is the shared one.
  StaticCrawls fresh;
  const auto alone = dafs(second, nullptr);
  const auto shared_first = dafs(first, &fresh);
  const auto shared_second = dafs(second, &fresh);
  REQUIRE(alone.size() == 1);
  REQUIRE(shared_second.size() == 1);
  CHECK(shared_second[0].static_peak == alone[0].static_peak);
  CHECK(shared_first[0].static_peak == alone[0].static_peak);
  // The acceleration recorder has no static counterpart: a key of the displacement alone.
  AssembledMatrices matrices(*first.deck.model, first.map);
  CHECK_FALSE(crawl_key(matrices, first.problem, {&first.deck.recorders[1]}, first.window(), 400));
}
