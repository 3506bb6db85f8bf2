// Study files: value ranges, random sampling (each distribution checked by a Kolmogorov-Smirnov
// test at a fixed seed), cases that can be drawn alone, Latin hypercube strata, the statistics
// of a column, and errors that point into the study file itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "io/study.hpp"
#include "io/study_statistics.hpp"
#include "io/study_values_check.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

const std::string lab = test::source_path("examples/seed-lab/lab-crossing.xml");

// Writes a study of the lab crossing with `body` inside <study ...>; returns its path.
std::string study_file(const std::string& name, const std::string& root_attributes, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / "trestle_test_study_sampling";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".xml");
  std::ofstream(file) << "<study version=\"1\" name=\"" << name << "\" deck=\"" << lab << "\"" << root_attributes << ">\n"
                      << body << "  <result name=\"d\" history=\"midspan\"/>\n</study>\n";
  return file.string();
}

std::vector<double> column(const std::vector<StudyCase>& cases, std::size_t i) {
  std::vector<double> v;
  for (const auto& c : cases) v.push_back(std::stod(c.values[i]));
  return v;
}

// The Kolmogorov-Smirnov statistic of `x` against the CDF F.
template <class Cdf>
double ks_statistic(std::vector<double> x, Cdf F) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = F(x[i]);
    d = std::max({d, (static_cast<double>(i) + 1) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// The InputError of `f`, which must throw one in `file` at `line`.
std::string error_at(const std::function<void()>& f, const std::string& file, int line, int column) {
  try {
    f();
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.where().file == file);
    CHECK(e.where().line == line);
    CHECK(e.where().column == column);
    return e.what();
  }
  FAIL("no InputError");
  return {};
}

// 1-based column of `text` in line `line` (1-based) of a file.
int column_of(const std::string& file, int line, const std::string& text) {
  std::ifstream in(file);
  std::string l;
  for (int k = 0; k < line; ++k) std::getline(in, l);
  return static_cast<int>(l.find(text)) + 1;
}

}  // namespace

TEST_CASE("splitmix64 gives the reference generator's outputs, so draws are the same on every machine") {
  // The first outputs of splitmix64 from state 0 (Steele, Lea and Flood 2014; Vigna's splitmix64.c).
  CHECK(splitmix64(0, 1) == 0xE220A8397B1DCDAFull);
  CHECK(splitmix64(0, 2) == 0x6E789E6AA1B965F4ull);
  CHECK(unit_draw(~0ull) == 1.0 - 0x1.0p-53);
  CHECK(unit_draw(0) == 0.0);
}

TEST_CASE("the normal quantile is within Acklam's stated relative error (1.15e-9) of the CDF's inverse") {
  for (double p : {1e-12, 1e-6, 0.001, 0.02425, 0.1, 0.3, 0.5 + 1e-6, 0.7, 0.9, 0.97575, 0.999, 1 - 1e-9}) {
    INFO("p = " << p);
    const double x = normal_quantile(p);
    // The reference: Newton's method on the CDF (erfc), from x.
    double ref = x;
    for (int k = 0; k < 4; ++k) {
      const double cdf = p < 0.5 ? normal_cdf(ref) : 1 - normal_cdf(-ref);
      ref -= (cdf - p) / (std::exp(-0.5 * ref * ref) / std::sqrt(2 * M_PI));
    }
    CHECK(std::abs(x - ref) <= 1.2e-9 * std::abs(ref));
  }
  CHECK(normal_quantile(0.5) == 0.0);
}

TEST_CASE("value ranges first:last and first:step:last, and ranges that are not") {
  const std::string f = study_file("ranges", "", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"0.5:0.25:1.5 2:4 7\"/>\n");
  const StudySpec s = read_study(f);
  CHECK(s.parameters[0].values == std::vector<std::string>{"0.5", "0.75", "1", "1.25", "1.5", "2", "3", "4", "7"});
  CHECK(s.n_cases() == 9);
  // 0.1:0.1:0.3 reaches 0.3 within rounding: three values, not two.
  CHECK(read_study(study_file("tenths", "", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"0.1:0.1:0.3\"/>\n"))
            .parameters[0]
            .values.size() == 3);
  const std::string down = study_file("down", "", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"3:1\"/>\n");
  CHECK_THAT(error_at([&] { read_study(down); }, down, 2, column_of(down, 2, "values=")), Contains("first <= last"));
  const std::string four = study_file("four", "", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1:2:3:4\"/>\n");
  CHECK_THAT(error_at([&] { read_study(four); }, four, 2, column_of(four, 2, "values=")), Contains("not a range"));
}

TEST_CASE("sampled values follow their distributions (Kolmogorov-Smirnov at seed 2026, 4000 samples)") {
  const std::string f = study_file("ks", " seed=\"2026\" samples=\"4000\"",
                                   "  <parameter name=\"u\" element=\"//vehicle\" attribute=\"speed\" distribution=\"uniform\" min=\"0.5\" max=\"1.5\"/>\n"
                                   "  <parameter name=\"n\" element=\"//vehicle\" attribute=\"offset\" distribution=\"normal\" mean=\"0.1\" std=\"0.02\"/>\n"
                                   "  <parameter name=\"l\" element=\"//vehicle\" attribute=\"start\" distribution=\"lognormal\" median=\"0.5\" log_std=\"0.3\"/>\n"
                                   "  <parameter name=\"c\" element=\"//road\" attribute=\"class\" distribution=\"choice\" values=\"A B C\"/>\n"
                                   "  <parameter name=\"s\" element=\"//road\" attribute=\"seed\" distribution=\"seed\"/>\n");
  const StudySpec s = read_study(f);
  REQUIRE(s.n_cases() == 4000);
  const auto cases = study_cases(s);
  const double n = 4000, critical = 1.628 / std::sqrt(n);  // the 1 % critical value of the KS statistic
  const double du = ks_statistic(column(cases, 0), [](double x) { return std::clamp((x - 0.5) / 1.0, 0.0, 1.0); });
  const double dn = ks_statistic(column(cases, 1), [](double x) { return normal_cdf((x - 0.1) / 0.02); });
  const double dl = ks_statistic(column(cases, 2), [](double x) { return normal_cdf(std::log(x / 0.5) / 0.3); });
  const double ds = ks_statistic(column(cases, 4), [](double x) { return std::clamp((x - 1) / 0x1.0p31, 0.0, 1.0); });
  INFO("D: uniform " << du << ", normal " << dn << ", lognormal " << dl << ", seed " << ds << "; critical " << critical);
  CHECK(du < critical);
  CHECK(dn < critical);
  CHECK(dl < critical);
  CHECK(ds < critical);
  // The choice: each value a third of the time (chi-square with 2 degrees of freedom, 1 %: 9.21).
  std::map<std::string, double> count;
  for (const auto& c : cases) count[c.values[3]] += 1;
  double chi2 = 0;
  for (const char* v : {"A", "B", "C"}) chi2 += std::pow(count[v] - n / 3, 2) / (n / 3);
  CHECK(count.size() == 3);
  CHECK(chi2 < 9.21);
  // Seeds are whole numbers in [1, 2^31] and differ from case to case.
  std::set<std::string> seeds;
  for (const auto& c : cases) seeds.insert(c.values[4]);
  CHECK(seeds.size() > 3990);
  for (double x : column(cases, 4)) CHECK((x >= 1 && x <= 0x1.0p31 && x == std::floor(x)));
}

TEST_CASE("any case can be drawn alone, and a new parameter changes no other's draws") {
  const std::string body = "  <parameter name=\"u\" element=\"//vehicle\" attribute=\"speed\" distribution=\"uniform\" min=\"0.5\" max=\"1.5\"/>\n"
                           "  <parameter name=\"lane\" element=\"//vehicle\" attribute=\"offset\" values=\"-0.1 0 0.1\"/>\n";
  const StudySpec s = read_study(study_file("alone", " seed=\"7\" samples=\"50\"", body));
  const auto cases = study_cases(s);
  REQUIRE(cases.size() == 150);  // 3 lanes x 50 samples, the samples fastest
  CHECK(cases[49].values[1] == "-0.1");
  CHECK(cases[50].values[1] == "0");
  for (std::size_t k : {1u, 17u, 150u}) {
    const StudyCase one = study_case(s, k);
    CHECK(one.values == cases[k - 1].values);
    CHECK(one.seed == case_seed(7, k));
  }
  const StudySpec more = read_study(study_file("alone_more", " seed=\"7\" samples=\"50\"",
                                               body + "  <parameter name=\"m\" element=\"//vehicle\" attribute=\"start\" distribution=\"normal\" mean=\"-0.5\" std=\"0.01\"/>\n"));
  const auto more_cases = study_cases(more);
  for (std::size_t k = 0; k < cases.size(); ++k) CHECK(more_cases[k].values[0] == cases[k].values[0]);
  // Another study seed, other values.
  const auto other = study_cases(read_study(study_file("alone_other", " seed=\"8\" samples=\"50\"", body)));
  CHECK(other[0].values[0] != cases[0].values[0]);
}

TEST_CASE("Latin hypercube sampling puts one sample in each stratum of each parameter") {
  const StudySpec s = read_study(study_file("latin", " seed=\"3\" samples=\"200\" sampling=\"latin\"",
                                            "  <parameter name=\"u\" element=\"//vehicle\" attribute=\"speed\" distribution=\"uniform\" min=\"0\" max=\"2\"/>\n"
                                            "  <parameter name=\"n\" element=\"//vehicle\" attribute=\"offset\" distribution=\"normal\" mean=\"0\" std=\"1\"/>\n"));
  const auto cases = study_cases(s);
  std::set<long> u_strata, n_strata;
  for (const auto& c : cases) {
    u_strata.insert(static_cast<long>(std::floor(std::stod(c.values[0]) / 2 * 200)));
    n_strata.insert(static_cast<long>(std::floor(normal_cdf(std::stod(c.values[1])) * 200)));
  }
  CHECK(u_strata.size() == 200);
  CHECK(n_strata.size() >= 199);  // 12 printed digits may move a value across a stratum's edge
  CHECK(study_case(s, 123).values == cases[122].values);
}

TEST_CASE("column statistics: NumPy's defaults (linear percentiles, ddof = 1) on 1 ... 10") {
  std::vector<double> v{7, 2, 9, 1, 5, 10, 3, 8, 6, 4};
  const ColumnStatistics s = column_statistics(v);
  CHECK(s.count == 10);
  CHECK_THAT(s.mean, WithinAbs(5.5, 1e-15));
  CHECK_THAT(s.std, WithinRel(3.0276503540974917, 1e-15));  // numpy.std(v, ddof=1)
  CHECK_THAT(s.p5, WithinAbs(1.45, 1e-14));                 // numpy.percentile(v, 5)
  CHECK_THAT(s.p50, WithinAbs(5.5, 1e-14));
  CHECK_THAT(s.p95, WithinAbs(9.55, 1e-14));
  CHECK(s.min == 1);
  CHECK(s.max == 10);
  const ColumnStatistics one = column_statistics({4.0});
  CHECK((one.count == 1 && one.std == 0 && one.p5 == 4 && one.p95 == 4));
  CHECK(std::isnan(column_statistics({}).mean));
}

TEST_CASE("a bad study file gets a file:line:column error pointing into the study") {
  SECTION("an attribute the schema does not have") {
    const std::string f = study_file("bad_attr", "", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" valuez=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(f); }, f, 2, column_of(f, 2, "valuez")), Contains("no attribute 'valuez'"));
  }
  SECTION("a word that is not one of a choice's, at the attribute, naming the words it takes") {
    const std::string f = study_file("bad_kind", " samples=\"3\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" distribution=\"gaussian\" mean=\"1\" std=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(f); }, f, 2, column_of(f, 2, "distribution=")),
               Contains("one of: uniform, normal, lognormal, choice, seed") && Contains("'gaussian'"));
    const std::string g = study_file("bad_sampling", " sampling=\"lhs\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(g); }, g, 1, column_of(g, 1, "sampling=")), Contains("one of: random, latin"));
    const fs::path dir = fs::temp_directory_path() / "trestle_test_study_sampling";
    const std::string h = (dir / "bad_peak.xml").string();
    std::ofstream(h) << "<study version=\"1\" name=\"bad_peak\" deck=\"" << lab << "\">\n"
                     << "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1\"/>\n"
                     << "  <result name=\"d\" history=\"midspan\" window=\"run\" peak=\"mean\"/>\n</study>\n";
    CHECK_THAT(error_at([&] { read_study(h); }, h, 3, column_of(h, 3, "peak=")), Contains("one of: abs, max, min, daf"));
  }
  SECTION("an attribute given twice, at the second; a required one empty, at the element") {
    const std::string f = study_file("twice", "", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1\" values=\"2\"/>\n");
    CHECK_THAT(error_at([&] { read_study(f); }, f, 2, column_of(f, 2, "values=\"2")), Contains("given twice"));
    const std::string g = study_file("empty_name", "", "  <parameter name=\"\" element=\"//vehicle\" attribute=\"speed\" values=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(g); }, g, 2, 4), Contains("<parameter> needs name="));
    const std::string h = study_file("no_step", "", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" from=\"1\" to=\"2\"/>\n");
    CHECK_THAT(error_at([&] { read_study(h); }, h, 2, 4), Contains("<parameter> needs step="));
  }
  SECTION("a distribution without its parameters, or with another's") {
    const std::string f = study_file("bad_normal", " samples=\"3\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" distribution=\"normal\" mean=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(f); }, f, 2, 4), Contains("needs std"));  // at the element's name
    const std::string g = study_file("bad_mix", " samples=\"3\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" distribution=\"uniform\" min=\"1\" max=\"2\" std=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(g); }, g, 2, column_of(g, 2, "std=")), Contains("does not belong"));
    const std::string h = study_file("bad_std", " samples=\"3\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" distribution=\"normal\" mean=\"1\" std=\"-1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(h); }, h, 2, column_of(h, 2, "std=")), Contains("std"));
  }
  SECTION("samples without anything drawn, and a bad seed") {
    const std::string f = study_file("bad_samples", " samples=\"3\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(f); }, f, 1, column_of(f, 1, "samples=")), Contains("no <parameter> has a distribution"));
    const std::string g = study_file("bad_seed", " seed=\"x\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1\"/>\n");
    CHECK_THAT(error_at([&] { read_study(g); }, g, 1, column_of(g, 1, "seed=")), Contains("whole number"));
  }
  SECTION("group_by naming no parameter, or a drawn number") {
    const std::string f = study_file("bad_group", " group_by=\"w\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1 2\"/>\n");
    CHECK_THAT(error_at([&] { read_study(f); }, f, 1, column_of(f, 1, "group_by=")), Contains("names no <parameter>"));
    const std::string g = study_file("bad_group_drawn", " samples=\"3\" group_by=\"v\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" distribution=\"uniform\" min=\"1\" max=\"2\"/>\n");
    CHECK_THAT(error_at([&] { read_study(g); }, g, 1, column_of(g, 1, "group_by=")), Contains("drawn from a distribution"));
  }
  SECTION("a result window with at") {
    const fs::path dir = fs::temp_directory_path() / "trestle_test_study_sampling";
    const std::string f = (dir / "bad_at.xml").string();
    std::ofstream(f) << "<study version=\"1\" name=\"bad_at\" deck=\"" << lab << "\">\n"
                     << "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" values=\"1\"/>\n"
                     << "  <result name=\"d\" history=\"midspan\" at=\"1\" peak=\"max\"/>\n</study>\n";
    CHECK_THAT(error_at([&] { read_study(f); }, f, 3, column_of(f, 3, "peak=")), Contains("does not apply"));
  }
  SECTION("a value the deck refuses, at its place in the study, not in a case deck") {
    const std::string f = study_file("bad_value", "", "  <parameter name=\"dt\" element=\"//transient\" attribute=\"dt\" values=\"0.001 -0.002\"/>\n");
    const StudySpec s = read_study(f);
    const std::string what = error_at([&] { check_study_values(s, study_cases(s), test::with_vbi()); }, f, 2, column_of(f, 2, "values="));
    CHECK_THAT(what, Contains("parameter 'dt' = '-0.002'"));
    CHECK_THAT(what, Contains("dt"));
    CHECK(what.find("case_") == std::string::npos);
    // A drawn number is checked at the extremes the cases draw; an option at its <set>.
    const std::string g = study_file("bad_draw", " samples=\"20\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" distribution=\"uniform\" min=\"-1\" max=\"1\"/>\n");
    const StudySpec sg = read_study(g);
    CHECK_THAT(error_at([&] { check_study_values(sg, study_cases(sg), test::with_vbi()); }, g, 2, column_of(g, 2, "distribution=")),
               Contains("parameter 'v'"));
    const std::string h = study_file("bad_option", "", "  <parameter name=\"o\">\n    <option value=\"x\"><set element=\"//transient\" attribute=\"duration\" value=\"zero\"/></option>\n  </parameter>\n");
    const StudySpec sh = read_study(h);
    CHECK_THAT(error_at([&] { check_study_values(sh, study_cases(sh), test::with_vbi()); }, h, 3, column_of(h, 3, "value=\"zero")),
               Contains("parameter 'o' = 'x'"));
    // Values the deck takes pass.
    const StudySpec good = read_study(study_file("good_value", " samples=\"5\"", "  <parameter name=\"v\" element=\"//vehicle\" attribute=\"speed\" distribution=\"uniform\" min=\"0.8\" max=\"1.2\"/>\n"));
    CHECK_NOTHROW(check_study_values(good, study_cases(good), test::with_vbi()));
    // A road seed applies only to the rough road another parameter's option makes: checked with it.
    const StudySpec together = read_study(study_file("good_together", " samples=\"5\"",
        "  <parameter name=\"road\"><option value=\"A\"><set element=\"//road\" attribute=\"type\" value=\"iso8608\"/></option></parameter>\n"
        "  <parameter name=\"seed\" element=\"//road\" attribute=\"seed\" distribution=\"seed\"/>\n"));
    CHECK_NOTHROW(check_study_values(together, study_cases(together), test::with_vbi()));
    // Without it, the seed is the value refused, at its parameter.
    const std::string alone = study_file("bad_alone", " samples=\"5\"", "  <parameter name=\"seed\" element=\"//road\" attribute=\"seed\" distribution=\"seed\"/>\n");
    const StudySpec sa = read_study(alone);
    CHECK_THAT(error_at([&] { check_study_values(sa, study_cases(sa), test::with_vbi()); }, alone, 2, column_of(alone, 2, "distribution=")),
               Contains("parameter 'seed'"));
  }
}
