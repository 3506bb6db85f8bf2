#include "recorder_names.hpp"

#include <set>

#include "plugins/vbi/vbi_problem.hpp"
#include "plugins/vbi/vbi_results.hpp"

namespace trestle::app {

TimeCommand time_command_of(const Deck& deck) {
  const auto* problem = deck.model->find_extension<vbi::VbiProblem>();
  return problem && !problem->vehicles.empty() ? TimeCommand::run : TimeCommand::transient;
}

void check_recorder_names(const Deck& deck, TimeCommand command) {
  std::set<std::string> taken{"summary"};
  const char* name = command == TimeCommand::run ? "run" : "transient";
  if (command == TimeCommand::transient) {
    taken.insert("peaks");
  } else {
    taken.insert("events");
    if (const auto* problem = deck.model->find_extension<vbi::VbiProblem>())
      for (const auto& h : vbi::make_run_histories(*problem)) taken.insert(h->history().name());
  }
  for (const RecorderSpec& r : deck.recorders)
    if (taken.count(r.name))
      throw InputError(r.where, "recorder name '" + r.name + "' is taken by a file that trestle " + name + " writes (" +
                                    r.name + ".csv, .md or .json); choose another");
}

}  // namespace trestle::app
