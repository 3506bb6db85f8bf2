#pragma once
// The schema of a study file (io/study.hpp): what read_study accepts, and what the deck
// reference (docs/deck-reference.md) and `trestle study --help` say about it. Each attribute is
// declared once, bound to the member it fills (core/schema_binding.hpp); the reader adds the
// rules across attributes (a distribution's own parameters, a range, a result's window).

#include <optional>
#include <string>

#include "core/parameter.hpp"
#include "core/schema_binding.hpp"
#include "io/study.hpp"

namespace trestle {

// A <study> as written: the StudySpec members it fills, and group_by by name (the reader finds
// the parameter).
struct StudyInput {
  StudySpec spec;
  std::string group_by;
};

// A <parameter> as written: its name, unit, element and attribute, and what the reader turns
// into its values or its distribution.
struct StudyParameterInput {
  StudyParameter parameter;
  std::optional<std::string> values;
  std::optional<double> from, to, step;
  std::optional<Distribution::Kind> distribution;
  std::optional<double> min, max, mean, std_dev, median, log_std;
};

struct StudyOptionInput {
  std::string value;
};

struct StudyBindings {
  FieldBinding<StudySet> set;
  FieldBinding<StudyOptionInput> option;
  FieldBinding<StudyParameterInput> parameter;
  FieldBinding<StudyResult> result;
  FieldBinding<StudyInput> study;  // its schema has the others as children
};
const StudyBindings& study_bindings();

// sampling="random|latin", the words of StudySpec::latin (the tables write it back).
const ChoiceTable<bool>& study_sampling_choices();

// <study> and, as its children, <parameter> (with <option> and <set>) and <result>.
const Schema& study_schema();
// The child schema of `parent` for `tag` (a programming error if it has none).
const Schema& study_child_schema(const Schema& parent, const std::string& tag);
// A plain-text summary of the study format for `trestle study --help`, from the schema.
std::string study_format_text();

}  // namespace trestle
