// output: output step, harmonics, span stations.
#include "case_reader_detail.hpp"

namespace rotorsim::case_reader_detail {

void Reader::readOutput(const MapView& top, const BeamRange& beam, CaseSpec& c) const {
  int every = c.analysis.output_every;
  if (const Tree* n = top.get("output")) {
    const MapView om = map(*n, "output", {"every", "harmonics", "stations_r_over_R"});
    if (auto v = optInteger(om, "every", kAtLeast1)) every = static_cast<int>(*v);
    if (auto v = optInteger(om, "harmonics",
                            ICheck{[](long long h) { return h >= 1 && h <= 200; }, "an integer in [1, 200]"}))
      c.output.harmonics = static_cast<int>(*v);
    if (const Tree* st = om.get("stations_r_over_R")) {
      const std::string sp = om.at("stations_r_over_R");
      if (st->kind != Tree::Kind::Seq || st->items.empty())
        fail(*st, sp, "wrong type: got " + describe(*st), "a non-empty list of r/R in (0, 1]");
      const double R = c.rotor.radius_m > 0 ? c.rotor.radius_m : beam.r1;
      for (std::size_t i = 0; i < st->items.size(); ++i) {
        const double v = number(st->items[i], indexed(sp, i),
                                Check{[](double x) { return x > 0.0 && x <= 1.0; }, "r/R in (0, 1]"});
        if (v * R < beam.r0 - beam.tol)
          fail(st->items[i], indexed(sp, i),
               "out of range: r/R = " + fmt(v) + " is inboard of the blade root (r/R = " + fmt(beam.r0 / R) +
                   ")",
               "r/R on the blade, in [" + fmt(beam.r0 / R) + ", 1]");
        c.output.stations_r_over_R.push_back(v);
      }
    }
  }
  c.output.every = every;
  c.analysis.output_every = every;
}

}  // namespace rotorsim::case_reader_detail
