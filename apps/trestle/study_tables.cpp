#include "study_tables.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/study_schema.hpp"

namespace trestle::app {

namespace {

// ok, failed: REASON, or the message of a case an interrupt kept from finishing ("not run: ...").
std::string case_status(const CaseOutcome& o) {
  if (o.ok) return "ok";
  return o.interrupted ? o.message : "failed: " + o.message;
}

constexpr const char* percentile_rule =
    "std: sample standard deviation (divisor count - 1); p5, p50, p95: linear interpolation between order statistics "
    "(Hyndman and Fan type 7); over the cases that ran";

std::string cell_text(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += std::string("\\") + c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::optional<double> as_number(const std::string& text) {
  std::size_t used = 0;
  try {
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// The statistics blocks of the tables: over all the cases (no group value), then, with the
// study's group_by, over each value of that parameter (the value shown in its column).
struct StatisticsBlock {
  std::string group_value;
  std::vector<const ColumnStatistics*> columns;  // per column
};

std::vector<StatisticsBlock> statistics_blocks(const StudySpec& study, const std::vector<StudyColumn>& columns) {
  std::vector<StatisticsBlock> blocks(1);
  for (const StudyColumn& c : columns) blocks[0].columns.push_back(&c.statistics);
  if (!study.group_by) return blocks;
  const StudyParameter& p = study.parameters[*study.group_by];
  for (std::size_t g = 0; g < p.values.size(); ++g) {
    StatisticsBlock b{p.values[g], {}};
    for (const StudyColumn& c : columns) b.columns.push_back(&c.group_statistics[g]);
    blocks.push_back(std::move(b));
  }
  return blocks;
}

// A column's text in a statistics row: the statistic, the group's value in the group column.
std::string statistics_cell(const StudySpec& study, const std::vector<StudyColumn>& columns, const StatisticsBlock& b,
                            std::size_t column, std::size_t which) {
  if (study.group_by && column == *study.group_by) return b.group_value;
  return columns[column].has_statistics ? cell_text(statistic(*b.columns[column], which)) : "";
}

void write_csv(const std::string& path, const StudySpec& study, const std::vector<StudyCase>& cases,
               const std::vector<CaseOutcome>& outcomes, const std::vector<StudyColumn>& columns) {
  const std::size_t n_parameters = study.parameters.size();
  std::vector<std::string> header{"case"};
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i == n_parameters) header.push_back("status");
    header.push_back(columns[i].name);
  }
  CsvWriter csv(path, header);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    csv.cell(static_cast<double>(cases[k].index));
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i == n_parameters) csv.cell(case_status(outcomes[k]));
      if (columns[i].result && outcomes[k].ok) csv.cell(columns[i].numbers[k]);
      else csv.cell(columns[i].text[k]);
    }
    csv.end_row();
  }
  // The statistics rows: their case cell names the statistic; columns without statistics stay
  // empty, but for the group column, which holds the group's value.
  for (const StatisticsBlock& b : statistics_blocks(study, columns))
    for (std::size_t s = 0; s < statistic_names.size(); ++s) {
      csv.cell(std::string(statistic_names[s]));
      for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i == n_parameters) csv.cell("");
        const double v = statistic(*b.columns[i], s);
        if (study.group_by && i == *study.group_by) csv.cell(b.group_value);
        else if (columns[i].has_statistics && !std::isnan(v)) csv.cell(v);
        else csv.cell("");
      }
      csv.end_row();
    }
  csv.close();
}

void write_md(const std::string& path, const StudySpec& study, const std::vector<StudyCase>& cases,
              const std::vector<CaseOutcome>& outcomes, const std::vector<StudyColumn>& columns) {
  const std::size_t n_parameters = study.parameters.size();
  AtomicFile file(path);
  std::ostream& md = file.stream();
  auto header = [&](const char* first) {
    md << "| " << first << " |";
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i == n_parameters) md << " status |";
      md << " " << columns[i].name << (columns[i].unit.empty() ? "" : " (" + columns[i].unit + ")") << " |";
    }
    md << "\n|---|";
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i == n_parameters) md << "---|";
      md << (columns[i].result ? "---:|" : "---|");
    }
    md << "\n";
  };
  md << "# " << (study.title.empty() ? "Study " + study.name : study.title) << "\n\n"
     << "Study `" << study.path << "` on `" << study.deck << "`; the deck of each case is in `" << study.name
     << "/`, its summary in `" << study.name << "/case_NNN/`. Results are peaks over the run (abs: largest magnitude; "
     << "daf: dynamic amplification factor) unless the study says otherwise.\n\n## Statistics\n\n"
     << percentile_rule << ".\n\n";
  const auto blocks = statistics_blocks(study, columns);
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    if (bi == 1) md << "\n## Statistics by " << study.parameters[*study.group_by].name << "\n\n";
    if (bi <= 1) header("statistic");
    for (std::size_t s = 0; s < statistic_names.size(); ++s) {
      md << "| " << statistic_names[s] << " |";
      for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i == n_parameters) md << " |";
        md << " " << statistics_cell(study, columns, blocks[bi], i, s) << " |";
      }
      md << "\n";
    }
  }
  md << "\n## Cases\n\n";
  header("case");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    md << "| " << cases[k].index << " |";
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i == n_parameters) md << " " << (case_status(outcomes[k])) << " |";
      md << " " << (columns[i].result ? cell_text(columns[i].numbers[k]) : columns[i].text[k]) << " |";
    }
    md << "\n";
  }
  file.commit();
}

void write_json(const std::string& path, const StudySpec& study, const std::vector<StudyCase>& cases,
                const std::vector<CaseOutcome>& outcomes, const std::vector<StudyColumn>& columns) {
  AtomicFile file(path);
  std::ostream& j = file.stream();
  j << "{\n  \"study\": " << json_string(study.name) << ",\n  \"title\": " << json_string(study.title)
    << ",\n  \"file\": " << json_string(study.path) << ",\n  \"deck\": " << json_string(study.deck)
    << ",\n  \"seed\": " << json_string(std::to_string(study.seed)) << ",\n  \"samples\": " << study.samples
    << ",\n  \"sampling\": " << json_string(study_sampling_choices().name(study.latin))
    << ",\n  \"statistics_rule\": " << json_string(percentile_rule) << ",\n  \"columns\": [";
  for (std::size_t i = 0; i < columns.size(); ++i)
    j << (i ? ",\n" : "\n") << "    {\"name\": " << json_string(columns[i].name) << ", \"unit\": " << json_string(columns[i].unit)
      << ", \"kind\": " << json_string(columns[i].result ? "result" : "parameter") << "}";
  j << "\n  ],\n  \"cases\": [";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    j << (k ? ",\n" : "\n") << "    {\"case\": " << cases[k].index << ", \"seed\": " << json_string(std::to_string(cases[k].seed))
      << ", \"status\": " << json_string(case_status(outcomes[k])) << ", \"values\": {";
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const StudyColumn& c = columns[i];
      j << (i ? ", " : "") << json_string(c.name) << ": "
        << (c.result || c.numeric ? json_number(c.numbers[k]) : json_string(c.text[k]));
    }
    j << "}}";
  }
  // {"column": {"count": ..., ...}, ...} over one block's cases.
  auto statistics_object = [&](const StatisticsBlock& b, const std::string& indent) {
    j << "{";
    bool first = true;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (!columns[i].has_statistics) continue;
      j << (first ? "\n" : ",\n") << indent << "  " << json_string(columns[i].name) << ": {";
      for (std::size_t s = 0; s < statistic_names.size(); ++s)
        j << (s ? ", " : "") << json_string(std::string(statistic_names[s])) << ": " << json_number(statistic(*b.columns[i], s));
      j << "}";
      first = false;
    }
    j << "\n" << indent << "}";
  };
  const auto blocks = statistics_blocks(study, columns);
  j << "\n  ],\n  \"statistics\": ";
  statistics_object(blocks[0], "  ");
  if (study.group_by) {
    j << ",\n  \"group_by\": " << json_string(study.parameters[*study.group_by].name) << ",\n  \"group_statistics\": [";
    for (std::size_t bi = 1; bi < blocks.size(); ++bi) {
      j << (bi > 1 ? ",\n" : "\n") << "    {\"value\": " << json_string(blocks[bi].group_value) << ", \"statistics\": ";
      statistics_object(blocks[bi], "    ");
      j << "}";
    }
    j << "\n  ]";
  }
  j << "\n}\n";
  file.commit();
}

}  // namespace

std::vector<StudyColumn> study_columns(const StudySpec& study, const std::vector<StudyCase>& cases,
                                       const std::vector<CaseOutcome>& outcomes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<StudyColumn> columns;
  for (std::size_t i = 0; i < study.parameters.size(); ++i) {
    StudyColumn c;
    c.name = study.parameters[i].name, c.unit = study.parameters[i].unit, c.numeric = true;
    for (const StudyCase& sc : cases) {
      c.text.push_back(sc.values[i]);
      const auto v = as_number(sc.values[i]);
      c.numbers.push_back(v ? *v : nan);
      c.numeric = c.numeric && v.has_value();
    }
    columns.push_back(std::move(c));
  }
  for (std::size_t r = 0; r < study.results.size(); ++r) {
    StudyColumn c;
    c.name = study.results[r].name, c.unit = study.results[r].unit, c.result = c.numeric = true;
    for (const CaseOutcome& o : outcomes) {
      c.numbers.push_back(o.ok ? o.results[r] : nan);
      c.text.push_back(o.ok ? cell_text(o.results[r]) : "");
    }
    columns.push_back(std::move(c));
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    StudyColumn& c = columns[i];
    const bool seed = i < study.parameters.size() && study.parameters[i].drawn() &&
                      study.parameters[i].distribution->kind == Distribution::Kind::seed;
    c.has_statistics = c.numeric && !seed;
    // The statistics over the cases that ran, of those of one group value (npos: all).
    auto over = [&](std::size_t group_value) {
      std::vector<double> ran;
      for (std::size_t k = 0; k < outcomes.size(); ++k)
        if (outcomes[k].ok && !std::isnan(c.numbers[k]) &&
            (group_value == std::string::npos || cases[k].choice[*study.group_by] == group_value))
          ran.push_back(c.numbers[k]);
      return column_statistics(std::move(ran));
    };
    c.statistics = over(std::string::npos);
    if (study.group_by)
      for (std::size_t g = 0; g < study.parameters[*study.group_by].values.size(); ++g) c.group_statistics.push_back(over(g));
  }
  return columns;
}

std::vector<std::string> write_study_tables(const StudySpec& study, const std::vector<StudyCase>& cases,
                                            const std::vector<CaseOutcome>& outcomes, const std::string& out_dir) {
  const std::vector<StudyColumn> columns = study_columns(study, cases, outcomes);
  const std::string base = out_dir + "/" + study.name;
  write_csv(base + ".csv", study, cases, outcomes, columns);
  write_md(base + ".md", study, cases, outcomes, columns);
  write_json(base + ".json", study, cases, outcomes, columns);
  return {base + ".csv", base + ".md", base + ".json"};
}

}  // namespace trestle::app
