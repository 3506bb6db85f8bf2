#pragma once
// Recorders: output writers (io/output_writer.hpp) that keep histories of chosen responses,
// track their peaks over every step, and write one CSV file each (time plus one column per
// channel, units in the header). Built from the deck's <recorders>.

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/dof_map.hpp"
#include "io/deck.hpp"
#include "io/history_rows.hpp"
#include "io/output_writer.hpp"
#include "solvers/rayleigh.hpp"
#include "solvers/transient.hpp"

namespace trestle {

struct Peak {
  double max = -std::numeric_limits<double>::infinity(), t_max = 0;
  double min = std::numeric_limits<double>::infinity(), t_min = 0;
  void update(double v, double t);
};

class HistoryRecorder final : public OutputWriter {
 public:
  struct Channel {
    std::string name;  // e.g. "mid_uz"
    std::string unit;  // e.g. "m"
    std::function<double(const ResponseView&)> value;
  };
  HistoryRecorder(std::string name, std::vector<Channel> channels, int every);

  void observe(const ResponseView& r) override;
  // Peaks only over t0 <= t <= t1 (the rows keep every step).
  void set_peak_window(double t0, double t1) { peak_t0_ = t0, peak_t1_ = t1; }
  const std::string& name() const { return name_; }
  const std::vector<Channel>& channels() const { return channels_; }
  const std::vector<Peak>& peaks() const { return peaks_; }
  // Recorded rows: time then one value per channel.
  const HistoryRows& rows() const { return rows_; }
  // Writes DIR/NAME.csv; returns its path.
  std::string write_csv(const std::string& dir) const;
  // Writes its CSV file where `results` says (RESULTS/NAME.csv).
  std::vector<std::string> write(const ResultSet& results) const override { return {write_csv(results.dir())}; }
  double bytes_bound(long n_steps) const override { return csv_bytes_bound(n_steps); }
  // The most bytes DIR/NAME.csv takes after `n_steps` steps (26 characters a number, 24 is the
  // longest a double prints as with 17 digits), plus a file system block.
  double csv_bytes_bound(long n_steps) const;

 private:
  std::string name_;
  std::vector<Channel> channels_;
  int every_;
  double peak_t0_ = -std::numeric_limits<double>::infinity(), peak_t1_ = std::numeric_limits<double>::infinity();
  std::vector<Peak> peaks_;
  std::vector<double> values_;  // this step's, before they go into rows_ (no allocation a step)
  HistoryRows rows_;
};

// Builds the deck's recorders. `rayleigh` enters the damping part of reactions. The recorders
// refer to the deck's model (element force channels hold its elements): keep the deck alive.
std::vector<std::unique_ptr<HistoryRecorder>> make_recorders(const Deck& deck, const DofMap& map,
                                                            const RayleighDamping& rayleigh);

// The most bytes the final writes of a run take: the histories' CSV files, their peaks and
// summaries (400 bytes a channel), `frames` entries of .pvd collections, and 64 KiB besides.
double final_writes_bound(const std::vector<const HistoryRecorder*>& histories, long n_steps, long frames);

// Writes peaks.csv (one row per channel) and returns its path.
std::string write_peaks_csv(const std::string& dir, const std::vector<std::unique_ptr<HistoryRecorder>>& recorders);

}  // namespace trestle
