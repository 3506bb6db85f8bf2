#pragma once
// Parameter studies: a study file names a deck, the parameters to vary (each an attribute of
// the deck, found by an XPath expression, or a named option that sets several), and the peak
// responses to tabulate. Every combination of the parameters' values is a case; each case is
// written out as a complete deck of its own (includes inlined, file paths made absolute), so
// that it can be read, rerun and reported on like any other deck.
//
//   <study version="1" name="speed" deck="../lab-crossing.xml">
//     <parameter name="speed" unit="m/s" element="//vehicle[@id='car']" attribute="speed" values="0.5 1.0 1.5"/>
//     <parameter name="support_model">
//       <option value="1"/>
//       <option value="3"><set element="//support" attribute="kry" value="2e4"/></option>
//     </parameter>
//     <result name="midspan_displacement" unit="m" history="midspan" peak="abs"/>
//     <result name="midspan_daf" history="midspan" peak="daf"/>
//   </study>

#include <string>
#include <vector>

#include "core/input_limits.hpp"

namespace trestle {

struct StudySet {
  std::string element;    // XPath selecting one or more elements of the deck
  std::string attribute;  // set (or added) on each of them
  std::string value;
  SourceLocation where;
};

struct StudyParameter {
  std::string name, unit;
  std::vector<std::string> values;             // as written in the table
  std::vector<std::vector<StudySet>> sets;     // per value: what it changes in the deck
  SourceLocation where;
};

struct StudyResult {
  std::string name, unit;
  std::string history;  // a recorder of the deck, or a history of the run (vehicle_ID, contact_forces)
  std::string channel;  // empty: the history's only channel
  // daf: the dynamic amplification factor of a bridge response of a vehicle run (bridge_dafs.hpp)
  enum class Peak { abs, max, min, daf } peak = Peak::abs;
  SourceLocation where;
};

struct StudySpec {
  std::string path, name, title, deck;  // deck: absolute path
  std::vector<StudyParameter> parameters;
  std::vector<StudyResult> results;
};

// Reads and checks a study file; throws InputError (file:line:column) on any problem, and
// when an element expression selects nothing in the deck. The deck and the files it includes
// are bounded and confined by `limits` (a file_root confines the deck too).
StudySpec read_study(const std::string& path, const InputLimits& limits = {});

struct StudyCase {
  std::size_t index = 0;                 // 1-based
  std::vector<std::size_t> choice;       // value index of each parameter
  std::string deck_path;                 // the case's own deck
};

// Writes every case's deck into `dir` (case_001.xml, ...) and returns the cases, the first
// parameter varying slowest.
std::vector<StudyCase> write_case_decks(const StudySpec& study, const std::string& dir, const InputLimits& limits = {});

}  // namespace trestle
