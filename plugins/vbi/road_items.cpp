// The kinds of <road>, each with the attributes it takes (so none has to refuse another's).
#include "plugins/vbi/road_items.hpp"

#include <vector>

#include "core/input_limits.hpp"
#include "core/schema_binding.hpp"
#include "plugins/vbi/rail_irregularity.hpp"
#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

namespace {

template <class Options>
void add_spectrum_params(FieldBinding<Options>& b, const char* n_min, const char* n_max) {
  b.integer("seed", &Options::seed, "Seed of the random phases (same seed, same profile on every machine).")
      .defaults_to("1").at_least(0);
  b.real("n_min", &Options::n_min, "1/m", "Lowest spatial frequency, cycles/m.").defaults_to(n_min).positive();
  b.real("n_max", &Options::n_max, "1/m", "Highest spatial frequency, cycles/m.").defaults_to(n_max).positive();
  b.integer("n_harmonics", &Options::n_harmonics, "Number of harmonics.").defaults_to("1000").at_least(1).at_most(1000000);
}

// `o` is the binding of the band's Options (included in the road kind's own binding).
template <class Options>
void check_band(const FieldBinding<Options>& o, const ParamValues& p, const Options& band) {
  if (band.n_max > band.n_min) return;
  const bool at_max = o.given(p, &Options::n_max) || !o.given(p, &Options::n_min);
  throw InputError(at_max ? o.where(p, &Options::n_max) : o.where(p, &Options::n_min), "n_max must exceed n_min");
}

RoadType smooth() {
  auto s = std::make_shared<Schema>("smooth", "r = 0 on both wheel tracks.");
  return {s, [](const ItemInput&, const Model&) {
            TwoTrackProfile r;
            r.left = r.right = smooth_road();
            r.smooth = true;
            return r;
          }};
}

struct IsoInput {
  IsoRoughnessOptions options;
  TrackCorrelation tracks = TrackCorrelation::identical;
  double track_width = 0, kappa = 1;
};

FieldBinding<IsoRoughnessOptions> iso_options_binding() {
  FieldBinding<IsoRoughnessOptions> o("", "");
  o.choice("class", &IsoRoughnessOptions::road_class,
           {{"A", 'A'}, {"B", 'B'}, {"C", 'C'}, {"D", 'D'}, {"E", 'E'}, {"F", 'F'}, {"G", 'G'}, {"H", 'H'}},
           "Road class (geometric-mean Gd(n0) at n0 = 0.1 cycles/m, waviness 2).")
      .defaults_to("A");
  add_spectrum_params(o, "0.01", "10");
  o.real("contact_length", &IsoRoughnessOptions::contact_length, "m",
         "Tyre-patch smoothing: the profile averaged over this length (0: none).")
      .defaults_to("0").non_negative();
  return o;
}

FieldBinding<IsoInput> iso_binding(const FieldBinding<IsoRoughnessOptions>& o) {
  FieldBinding<IsoInput> b("iso8608", "A random profile of an ISO 8608 road class, a sum of harmonics with seeded phases.");
  b.include(o, [](IsoInput& in) -> IsoRoughnessOptions& { return in.options; });
  b.choice("tracks", &IsoInput::tracks,
           {{"identical", TrackCorrelation::identical}, {"independent", TrackCorrelation::independent},
            {"coherent", TrackCorrelation::coherent}},
           "Left and right wheel tracks.")
      .defaults_to("identical");
  b.real("track_width", &IsoInput::track_width, "m", "coherent: distance between the tracks.").defaults_to("0").non_negative();
  b.real("kappa", &IsoInput::kappa, "1", "coherent: coherence exp(-kappa n track_width) between the tracks.")
      .defaults_to("1").non_negative();
  return b;
}

RoadType iso8608() {
  auto o = std::make_shared<FieldBinding<IsoRoughnessOptions>>(iso_options_binding());
  auto b = std::make_shared<FieldBinding<IsoInput>>(iso_binding(*o));
  return {std::make_shared<Schema>(b->schema()), [o, b](const ItemInput& in, const Model&) {
            const IsoInput r = b->read(in.params);
            if (r.tracks != TrackCorrelation::coherent)
              for (double IsoInput::*coherent_only : {&IsoInput::track_width, &IsoInput::kappa})
                if (b->given(in.params, coherent_only))
                  throw InputError(b->where(in.params, coherent_only),
                                   b->name_of(coherent_only) + " applies to tracks=\"coherent\" only");
            check_band(*o, in.params, r.options);
            return iso_8608_profiles(r.options, r.tracks, r.track_width, r.kappa);
          }};
}

struct CsvInput {
  std::string file;
  double contact_length = 0;
};

RoadType csv(const std::string& tracks_reason) {
  auto b = std::make_shared<FieldBinding<CsvInput>>("csv", "A measured profile, from a file.");
  b->text("file", &CsvInput::file,
          "Path of the profile, relative to this file: columns x_m,r_m (both wheel tracks) or x_m,left_m,right_m; x as for "
          "every road (from the lane's start), interpolated linearly, and held at its first and last elevations beyond its "
          "ends.");
  b->real("contact_length", &CsvInput::contact_length, "m", "Tyre-patch smoothing: the profile averaged over this length (0: none).")
      .defaults_to("0").non_negative();
  auto s = std::make_shared<Schema>(b->schema());
  s->refusals.push_back({"tracks", tracks_reason});
  return {s, [b](const ItemInput& in, const Model& model) {
            const CsvInput r = b->read(in.params);
            // A bad file is reported at file=, where the deck wrote it.
            const SourceLocation where = b->where(in.params, &CsvInput::file);
            const std::string path = input_file_path(input_limits(model), in.where.file, r.file, where);
            try {
              return read_profile_csv(path, r.contact_length);
            } catch (const InputError&) {
              throw;
            } catch (const std::exception& e) {
              throw InputError(where, e.what());
            }
          }};
}

struct RailInput {
  RailIrregularityOptions options;
  bool independent = false;
};

RoadType rail(const char* name, RailSpectrum spectrum, const char* doc) {
  FieldBinding<RailInput> b(name, doc);
  auto options = std::make_shared<FieldBinding<RailIrregularityOptions>>("", "");
  FieldBinding<RailIrregularityOptions>& o = *options;
  if (spectrum == RailSpectrum::fra)
    o.integer("fra_class", &RailIrregularityOptions::fra_class, "FRA track class, 1 (worst) to 6 (best).")
        .defaults_to("6").at_least(1).at_most(6);
  // Wavelengths 80 m to 1 m unless given.
  add_spectrum_params(o, "0.0125", "1");
  b.include(o, [](RailInput& in) -> RailIrregularityOptions& { return in.options; });
  b.choice("tracks", &RailInput::independent, {{"identical", false}, {"independent", true}}, "Left and right rails.")
      .defaults_to("identical");
  auto binding = std::make_shared<FieldBinding<RailInput>>(std::move(b));
  return {std::make_shared<Schema>(binding->schema()), [options, binding, spectrum](const ItemInput& in, const Model&) {
            RailInput r;
            r.options.spectrum = spectrum;
            binding->fill(in.params, r);
            check_band(*options, in.params, r.options);
            TwoTrackProfile road;
            road.left = std::make_shared<HarmonicProfile>(rail_irregularity_harmonics(r.options, 0));
            road.right = r.independent ? std::make_shared<HarmonicProfile>(rail_irregularity_harmonics(r.options, 1)) : road.left;
            return road;
          }};
}

struct RoadInput {
  std::string id;
};

// The variant attribute: declared here, its words the kinds' names (Schema::add_variant), and
// read to pick the kind's builder, so its name is this constant.
constexpr const char* kind_attribute = "type";

}  // namespace

void register_roads(Registries& registries, const std::string& origin) {
  const std::vector<RoadType> types = {
      smooth(), iso8608(),
      csv("a csv road's tracks come from its file: columns x_m,r_m (both tracks) or x_m,left_m,right_m; tracks applies to "
          "iso8608 roads"),
      rail("fra", RailSpectrum::fra, "The rail vertical profile of an FRA track class (Hamid and Yang 1981)."),
      rail("german_low", RailSpectrum::german_low, "The German rail spectrum of low interference (docs/validation/railway.md)."),
      rail("german_high", RailSpectrum::german_high, "The German rail spectrum of high interference (docs/validation/railway.md)."),
  };
  FieldBinding<RoadInput> b("road", "A road surface profile for vehicles (attribute road= of <vehicle>): smooth, ISO 8608 random, measured, or a "
                   "rail profile; type= picks the kind, whose attributes follow. Its x is the distance along the lane from the "
                   "lane's start (from, or the grillage's x origin), for either direction: negative on the approach before the "
                   "start, past the lane's length beyond its end.");
  b.text("id", &RoadInput::id, "Name of the road.");
  b.declare(ParamSpec::choice(kind_attribute, {}, "The kind of profile (below)."));
  Schema s = b.schema();
  s.variant_attribute = kind_attribute;
  for (const RoadType& t : types) s.add_variant(t.schema);
  auto build = [types, b](const ItemInput& in, Model& model) {
    const auto& p = in.params;
    const RoadInput r = b.read(p);
    const std::string& type = p.text(kind_attribute);
    std::shared_ptr<TwoTrackProfile> road;
    for (const RoadType& t : types) {
      if (t.schema->name != type) continue;
      try {
        road = std::make_shared<TwoTrackProfile>(t.build(in, model));
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {  // a bad option from the roughness module (a csv road reports its file itself)
        throw InputError(in.where, e.what());
      }
    }
    if (!model.extension<VbiProblem>().roads.emplace(r.id, road).second)
      throw InputError(b.where(p, &RoadInput::id), "duplicate road id '" + r.id + "'");
  };
  registries.model_items.add("road", {s, build}, origin);
}

}  // namespace trestle::vbi
