#pragma once
// Parameter studies: a study file names a deck, the parameters to vary (each an attribute of
// the deck, found by an XPath expression, or a named option that sets several) and the results
// to tabulate. Listed values multiply into a grid of cases; a parameter with a distribution
// draws a value for each case instead, `samples` cases for each point of the grid. Each case
// is written out as a complete deck of its own (includes inlined, file paths made absolute),
// so that it can be read, rerun and reported on like any other deck. The format's schema is
// io/study_schema.cpp (documented in docs/deck-reference.md).
//
//   <study version="1" name="mc" deck="../lab-crossing.xml" seed="2026" samples="100">
//     <parameter name="speed" unit="m/s" element="//vehicle[@id='car']" attribute="speed"
//                distribution="uniform" min="0.5" max="1.5"/>
//     <parameter name="road_seed" element="//road" attribute="seed" distribution="seed"/>
//     <parameter name="lane" element="//vehicle" attribute="offset" values="-0.1:0.1:0.1"/>
//     <result name="midspan_daf" history="midspan" peak="daf"/>
//     <result name="wheel_force" unit="N" history="contact_forces" channel="car_wheel1_P" window="on_bridge"/>
//   </study>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/input_limits.hpp"
#include "io/study_sampling.hpp"

namespace trestle {

struct StudySet {
  std::string element;    // XPath selecting one or more elements of the deck
  std::string attribute;  // set (or added) on each of them
  std::string value;
  SourceLocation where;   // of the value in the study file
};

struct StudyParameter {
  std::string name, unit;
  std::vector<std::string> values;          // listed values or options, as written in the table
  std::vector<std::vector<StudySet>> sets;  // per value: what it changes in the deck
  // A drawn parameter: a number from `distribution` set on element/attribute, or (choice) one
  // of the values. Not drawn: the values enter the grid.
  std::optional<Distribution> distribution;
  std::string element, attribute;  // what varies (a drawn number is set here; listed values are in `sets`)
  SourceLocation where;            // the <parameter>
  SourceLocation values_where;     // the attribute that gives its values (values, distribution, ...)
  bool drawn() const { return distribution.has_value(); }
  bool drawn_number() const { return drawn() && distribution->kind != Distribution::Kind::choice; }
};

struct StudyResult {
  std::string name, unit;
  std::string history;  // a recorder of the deck, or a history of the run (vehicle_ID, contact_forces)
  std::string channel;  // empty: the history's only channel
  // daf: the dynamic amplification factor of a bridge response of a vehicle run (bridge_dafs.hpp)
  enum class Peak { abs, max, min, daf } peak = Peak::abs;
  // deck: the deck's own peak window (<vbi peaks>); times: [t0, t1].
  enum class Window { deck, run, on_bridge, times } window = Window::deck;
  double t0 = 0, t1 = 0;
  std::optional<double> at;  // the value at this time instead of a peak
  SourceLocation where;
};

struct StudySpec {
  std::string path, name, title, deck;  // deck: absolute path
  std::uint64_t seed = 1;
  std::size_t samples = 1;  // cases per point of the grid of listed values
  bool latin = false;       // Latin hypercube sampling
  // The parameter whose values also get statistics rows of their own (a listed one, or a
  // choice), if any.
  std::optional<std::size_t> group_by;
  std::vector<StudyParameter> parameters;
  std::vector<StudyResult> results;
  std::size_t n_grid() const;  // points of the grid of listed values
  std::size_t n_cases() const { return n_grid() * samples; }
};

// Reads and checks a study file; throws InputError (file:line:column) on any problem, and
// when an element expression selects nothing in the deck. The deck and the files it includes
// are bounded and confined by `limits` (a file_root confines the deck too).
StudySpec read_study(const std::string& path, const InputLimits& limits = {});

struct StudyCase {
  std::size_t index = 0;                 // 1-based
  std::uint64_t seed = 0;                // case_seed(study seed, index)
  std::vector<std::size_t> choice;       // per parameter: the value index, or npos for a drawn number
  std::vector<std::string> values;       // per parameter: the value as the table shows it
  std::string deck_path;                 // the case's own deck (empty until written)
  // What the case changes in the deck, parameter by parameter.
  std::vector<StudySet> sets(const StudySpec& study) const;
};

// Every case of the study, the first listed parameter varying slowest and the samples fastest;
// study_case(study, k) is case k alone, the same values.
std::vector<StudyCase> study_cases(const StudySpec& study);
StudyCase study_case(const StudySpec& study, std::size_t index);

// Writes every case's deck into `dir` (case_001.xml, ...) and returns the cases.
std::vector<StudyCase> write_case_decks(const StudySpec& study, const std::string& dir, const InputLimits& limits = {});

// The study's deck, includes inlined and file paths absolute, with `sets` applied, as text: what
// a case deck holds (io/study_values_check.hpp reads it to check the values).
std::string study_deck_text(const StudySpec& study, const std::vector<StudySet>& sets, const InputLimits& limits = {});

}  // namespace trestle
