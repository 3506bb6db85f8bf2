#pragma once
// The envelope of a run for ParaView: per node, over every committed step (not only the written
// frames), the largest and smallest displacement in x, y, z and the largest magnitude of the
// acceleration in x, y, z (the vertical one is acceleration_peak's Z). Written as envelope.vtu
// (the structure) and envelope_deck_ID.vtu (each grillage's surface), point arrays
// displacement_max, displacement_min, acceleration_peak (global axes; fixed DOFs 0).

#include <string>
#include <vector>

#include "core/dof_map.hpp"
#include "core/model.hpp"
#include "solvers/transient.hpp"

namespace trestle {

class EnvelopeFile final : public StepObserver {
 public:
  EnvelopeFile(const Model& model, const DofMap& map, std::string dir);
  void observe(const ResponseView& response) override;
  // Writes the files (of the steps observed so far) and returns their paths.
  std::vector<std::string> write() const;
  long steps() const { return steps_; }

 private:
  const Model& model_;
  const DofMap& map_;
  std::string dir_;
  std::vector<int> translations_;                      // free equations of ux, uy, uz
  std::vector<double> max_, min_, peak_acceleration_;  // per free equation (translations only)
  long steps_ = 0;
};

}  // namespace trestle
