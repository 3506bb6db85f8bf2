#include "io/recorders.hpp"

#include <algorithm>
#include <cmath>

#include "core/assembly.hpp"
#include "io/csv_writer.hpp"

namespace trestle {

void Peak::update(double v, double t) {
  if (v > max) max = v, t_max = t;
  if (v < min) min = v, t_min = t;
}

HistoryRecorder::HistoryRecorder(std::string name, std::vector<Channel> channels, int every)
    : name_(std::move(name)), channels_(std::move(channels)), every_(every), peaks_(channels_.size()),
      values_(channels_.size()), rows_(channels_.size() + 1) {}

void HistoryRecorder::observe(const ResponseView& r) {
  const bool keep = r.step % every_ == 0;
  // A step's time is t0 + step dt: the window's ends, computed the same way, may differ in the last bits.
  const double slack = 1e-9 * std::max(1.0, std::abs(r.t));
  const bool in_window = r.t >= peak_t0_ - slack && r.t <= peak_t1_ + slack;
  for (std::size_t k = 0; k < channels_.size(); ++k) {
    values_[k] = channels_[k].value(r);
    if (in_window) peaks_[k].update(values_[k], r.t);
  }
  if (!keep) return;
  rows_.push(r.t);
  for (const double v : values_) rows_.push(v);
}

std::string HistoryRecorder::write_csv(const std::string& dir) const {
  std::vector<std::string> header{"time_s"};
  for (const auto& c : channels_) header.push_back(c.unit.empty() ? c.name : c.name + "_" + c.unit);  // a count has no unit
  CsvWriter w(dir + "/" + name_ + ".csv", header);
  for (const HistoryRows::Row row : rows_) {
    for (double v : row) w.cell(v);
    w.end_row();
  }
  return w.close();
}

double HistoryRecorder::csv_bytes_bound(long n_steps) const {
  const double rows = static_cast<double>(n_steps / every_ + 2), header = 64.0 * static_cast<double>(channels_.size() + 1);
  return rows * 26.0 * static_cast<double>(channels_.size() + 1) + header + 4096.0;
}

double final_writes_bound(const std::vector<const HistoryRecorder*>& histories, long n_steps, long frames) {
  double bytes = 65536.0 + 600.0 * static_cast<double>(frames);  // a few collections, each old and new at once
  for (const HistoryRecorder* h : histories)
    bytes += h->csv_bytes_bound(n_steps) + 400.0 * static_cast<double>(h->channels().size());
  return bytes;
}

namespace {

std::string quantity_unit(RecordedQuantity quantity, Dof d) {
  const std::string base(dof_unit(d));
  switch (quantity) {
    case RecordedQuantity::velocity: return base + "/s";
    case RecordedQuantity::acceleration: return base + "/s^2";
    case RecordedQuantity::displacement: break;
  }
  return base;
}

std::vector<HistoryRecorder::Channel> node_channels(const RecorderSpec& r, const Model& model, const DofMap& map) {
  std::vector<HistoryRecorder::Channel> out;
  for (Dof d : r.dofs) {
    const int eq = map.equation(r.node, d);
    std::function<double(const ResponseView&)> f;
    if (eq < 0)
      f = [](const ResponseView&) { return 0.0; };  // a fixed DOF does not move
    else if (r.quantity == RecordedQuantity::velocity)
      f = [eq](const ResponseView& v) { return v.velocity(eq); };
    else if (r.quantity == RecordedQuantity::acceleration)
      f = [eq](const ResponseView& v) { return v.acceleration(eq); };
    else
      f = [eq](const ResponseView& v) { return v.displacement(eq); };
    out.push_back({model.nodes()[r.node].id + "_" + std::string(dof_name(d)), quantity_unit(r.quantity, d), f});
  }
  return out;
}

// Reaction of one fixed DOF: its rows of K, C, M times u, v, a, less the load applied there.
struct ReactionRow {
  int fixed_index;
  std::vector<int> eq;
  std::vector<double> k, c, m;
};

std::vector<HistoryRecorder::Channel> reaction_channels(const RecorderSpec& r, const Model& model, const DofMap& map,
                                                        const RayleighDamping& rayleigh) {
  using RowMajor = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
  const RowMajor K = assemble_fixed_free(model, map, MatrixKind::stiffness);
  const RowMajor M = assemble_fixed_free(model, map, MatrixKind::mass);
  RowMajor C = assemble_fixed_free(model, map, MatrixKind::damping);
  if (rayleigh.any()) C = RowMajor(C + rayleigh.alpha * M + rayleigh.beta * K);
  std::vector<HistoryRecorder::Channel> out;
  for (Dof d : r.dofs) {
    const int k = map.fixed_index(r.node, d);
    if (k < 0)
      throw InputError(r.where, "reaction_history '" + r.name + "': " + map.describe({r.node, d}) + " is not fixed");
    auto row = std::make_shared<ReactionRow>();
    row->fixed_index = k;
    std::map<int, std::array<double, 3>> entries;
    for (RowMajor::InnerIterator it(K, k); it; ++it) entries[it.col()][0] += it.value();
    for (RowMajor::InnerIterator it(C, k); it; ++it) entries[it.col()][1] += it.value();
    for (RowMajor::InnerIterator it(M, k); it; ++it) entries[it.col()][2] += it.value();
    for (const auto& [eq, kcm] : entries) {
      row->eq.push_back(eq);
      row->k.push_back(kcm[0]);
      row->c.push_back(kcm[1]);
      row->m.push_back(kcm[2]);
    }
    auto f = [row](const ResponseView& v) {
      double s = 0;
      for (std::size_t i = 0; i < row->eq.size(); ++i)
        s += row->k[i] * v.displacement(row->eq[i]) + row->c[i] * v.velocity(row->eq[i]) +
             row->m[i] * v.acceleration(row->eq[i]);
      if (v.load)
        for (std::size_t i = 0; i < v.load->fixed_index.size(); ++i)
          if (v.load->fixed_index[i] == row->fixed_index) s -= v.load->fixed_value[i];
      return s;
    };
    out.push_back({model.nodes()[r.node].id + "_reaction_" + std::string(dof_name(d)), std::string(dof_force_unit(d)), f});
  }
  return out;
}

std::vector<HistoryRecorder::Channel> element_channels(const RecorderSpec& r, const Model& model, const DofMap& map) {
  const Element& e = model.element(r.element, r.where);
  struct Cache {
    long step = -1;
    double t = 0;
    Eigen::VectorXd forces;
  };
  auto cache = std::make_shared<Cache>();
  std::vector<int> eqs;
  for (const DofRef& d : e.dofs()) eqs.push_back(map.equation(d.node, d.dof));
  auto forces = [cache, eqs, &e](const ResponseView& v) -> const Eigen::VectorXd& {
    if (cache->step != v.step || cache->t != v.t) {
      Eigen::VectorXd u(static_cast<Eigen::Index>(eqs.size()));
      for (std::size_t i = 0; i < eqs.size(); ++i) u[static_cast<Eigen::Index>(i)] = eqs[i] >= 0 ? v.displacement(eqs[i]) : 0.0;
      cache->forces = e.local_end_forces(u);
      // A load standing on the member between its nodes: K u misses its fixed-end forces.
      if (v.load)
        for (const ElementPointForce& p : v.load->point_forces)
          if (p.element == &e) cache->forces += e.fixed_end_forces(p.xi, p.force);
      cache->step = v.step;
      cache->t = v.t;
    }
    return cache->forces;
  };
  const std::vector<ResponseChannel> names = e.response_channels();
  if (names.empty())
    throw InputError(r.where, "element_forces: " + std::string(e.type()) + " '" + e.id() + "' reports no end forces (it names no response channels)");
  std::vector<HistoryRecorder::Channel> out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out.push_back({e.id() + "_" + names[i].label + std::to_string(names[i].end), names[i].unit,
                   [forces, i](const ResponseView& v) { return forces(v)[static_cast<Eigen::Index>(i)]; }});
  return out;
}

}  // namespace

std::vector<std::unique_ptr<HistoryRecorder>> make_recorders(const Deck& deck, const DofMap& map,
                                                            const RayleighDamping& rayleigh) {
  std::vector<std::unique_ptr<HistoryRecorder>> out;
  const Model& model = *deck.model;
  for (const RecorderSpec& r : deck.recorders) {
    std::vector<HistoryRecorder::Channel> channels;
    switch (r.type) {
      case RecorderType::node_history: channels = node_channels(r, model, map); break;
      case RecorderType::reaction_history: channels = reaction_channels(r, model, map, rayleigh); break;
      case RecorderType::element_forces: channels = element_channels(r, model, map); break;
    }
    out.push_back(std::make_unique<HistoryRecorder>(r.name, std::move(channels), r.every));
  }
  return out;
}

std::string write_peaks_csv(const std::string& dir, const std::vector<std::unique_ptr<HistoryRecorder>>& recorders) {
  CsvWriter w(dir + "/peaks.csv", {"recorder", "channel", "unit", "max", "t_max_s", "min", "t_min_s"});
  for (const auto& r : recorders)
    for (std::size_t k = 0; k < r->channels().size(); ++k) {
      const Peak& p = r->peaks()[k];
      w.cell(r->name()).cell(r->channels()[k].name).cell(r->channels()[k].unit).cell(p.max).cell(p.t_max).cell(p.min).cell(p.t_min);
      w.end_row();
    }
  return w.close();
}

}  // namespace trestle
