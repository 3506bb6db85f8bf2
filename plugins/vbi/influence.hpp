#pragma once
// Influence lines: the static responses the deck records, as a unit load or an axle train moves
// along a lane in steps (<analysis><influence><line .../></influence>). A unit load is a
// downward force of 1 N, so its lines are responses per newton; a train is a vehicle type
// standing on its static wheel loads (rigid-road shares). The deck's own loads are left out.
// On a grillage, a unit load's line may also sweep every longitudinal line of the deck: the
// influence surface.

#include <memory>
#include <string>
#include <vector>

#include "io/deck.hpp"
#include "io/recorders.hpp"
#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

struct InfluenceLineSpec {
  std::string id;
  std::string load;           // "unit" or a vehicle type id
  VehiclePlacement train;     // the load on its lane (start 0; its lanes, direction)
  double step = 0;            // m between positions
  bool surface = false;       // grillage, unit load: every longitudinal line of the deck
  const DeckGrid* grid = nullptr;
  SourceLocation where;
};

struct InfluenceSpecs {
  std::vector<InfluenceLineSpec> lines;
};

struct InfluenceResult {
  std::string id, load;
  // Positions: a unit load's distance along the lane (from the end it enters, for direction
  // backward); a train's travel, the distance of its centre of mass from that end.
  std::vector<double> positions;
  std::vector<std::string> channels, units;  // "recorder:channel"
  std::vector<std::vector<double>> values;   // [position][channel]
  // Surface (grillage): the global y of each longitudinal line and the
  // global x of each position, values[line][position][channel].
  std::vector<double> surface_y, surface_x;
  std::vector<std::vector<std::vector<double>>> surface;
};

struct EnvelopeEntry {
  std::string channel, unit;
  double max, at_max, min, at_min;  // values and the positions that give them
};

// The positions of a line: from where the train's first wheel enters to where its last leaves,
// in steps of `step` (the last one at the exit exactly).
std::vector<double> influence_positions(const InfluenceLineSpec& spec);

// Computes every line of the deck; recorders: make_recorders(deck, ...), in deck order. Channels
// with no static counterpart (velocities, accelerations) are left out.
std::vector<InfluenceResult> compute_influence(const Deck& deck, const DofMap& map,
                                               const std::vector<std::unique_ptr<HistoryRecorder>>& recorders);

std::vector<EnvelopeEntry> envelope(const InfluenceResult& r);

}  // namespace trestle::vbi
