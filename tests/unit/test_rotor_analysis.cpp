// The public API in memory: ChannelTable, RotorModel built in code, RotorAnalysis's results and observer.
// References: the statics of a cantilever (root loads of a dead tip force), and the analysis itself run
// with and without the observer taking the rows (the two must agree bit for bit).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "rotorsim/simulation/rotor_analysis.hpp"

using namespace rotorsim;

namespace {

/// The seed's Table 1 beam (L = 1 m, Ω = 10 rad/s) with a tip force P a3 (constant, or P sin 20t).
RotorModel seedBeam(double P, bool sine) {
  RotorModel m;
  m.rotor.omega_rad_s = 10.0;
  m.rotor.blade.length_m = 1.0;
  m.rotor.blade.elements = 10;
  const Eigen::Matrix<double, 6, 1> K =
      (Eigen::Matrix<double, 6, 1>() << 1e6, 1e20, 1e20, 50, 50, 1000).finished();
  m.rotor.blade.sections = {diagonalSection(0.0, K, 0.2, {1e-4, 1e-6, 1e-4})};
  PointLoad tip;
  tip.force_N = {0.0, 0.0, P};
  if (sine) {
    tip.time_function.type = TimeFunction::Type::Sine;
    tip.time_function.omega_rad_s = 20.0;
  }
  m.point_loads = {tip};
  m.resolve();
  return m;
}

AnalysisSettings transient(double t_end, int every) {
  AnalysisSettings s;
  s.analysis.type = AnalysisSpec::Type::Transient;
  s.analysis.dt_s = 1e-3;
  s.analysis.t_end_s = t_end;
  s.output.every = every;
  return s;
}

}  // namespace

TEST_CASE("ChannelTable: columns, rows, channels, filtering; a non-finite value is refused", "[unit]") {
  ChannelTable t("tip", {"time_s", "psi_deg", "blade", "u3_m"}, 1);
  t.append({0.0, 0.0, 1.0, 0.5});
  t.append({0.0, 0.0, 2.0, 0.25});
  t.append({0.1, 36.0, 1.0, 0.75});
  CHECK(t.rows() == 3);
  CHECK(t.isInteger(2));
  CHECK_FALSE(t.isInteger(3));
  CHECK(t.at(1, "u3_m") == 0.25);
  CHECK(t.where("blade", 1).channel("u3_m") == std::vector<double>{0.5, 0.75});
  CHECK_THROWS_AS(t.column("u4_m"), std::out_of_range);
  CHECK_THROWS_AS(t.append({0.2, 72.0, 1.0, std::numeric_limits<double>::quiet_NaN()}), NonFiniteOutput);
  CHECK(t.rows() == 3);  // nothing of the refused row was added
  t.dropRows();
  CHECK(t.rows() == 0);
  CHECK(t.rowsDropped() == 3);
  ChannelSet set;
  set.add(std::move(t));
  CHECK(set.find("tip") != nullptr);
  CHECK_THROWS_AS(set["span"], std::out_of_range);
}

TEST_CASE("RotorModel::resolve: derived radius, and errors naming the field", "[unit]") {
  RotorModel m = seedBeam(1.0, false);
  CHECK(m.rotor.radius_m == 1.0);
  RotorModel bad = m;
  bad.rotor.blade.sections[0].r_m = 2.0;
  CHECK_THROWS_WITH(bad.resolve(), Catch::Matchers::Contains("rotor.blade.sections[0].r_m"));
  bad = m;
  bad.rotor.blades = 0;
  CHECK_THROWS_WITH(bad.resolve(), Catch::Matchers::Contains("rotor.blades"));
}

TEST_CASE("RotorAnalysis::steady in memory: root loads of a dead tip force are the statics'", "[unit]") {
  // Not spinning, small load (tip deflection P L³/3EI = 7e-5 m): F3 = P and M2 = −P L to 1e-6 relative
  // (the deflection shortens the arm by ~1e-8 L).
  RotorModel m = seedBeam(0.01, false);
  m.rotor.omega_rad_s = 0.0;
  AnalysisSettings s;
  s.analysis.type = AnalysisSpec::Type::Static;
  const AnalysisResult r = RotorAnalysis(m, s).steady();
  REQUIRE(r.ok);
  CHECK(r.analysis == "static");
  const ChannelTable& root = r["root_loads"];
  REQUIRE(root.rows() == 1);
  CHECK(root.at(0, "F3_N") == Approx(0.01).epsilon(1e-6));
  CHECK(root.at(0, "M2_Nm") == Approx(-0.01).epsilon(1e-6));
  CHECK(r.statistics.unknowns > 0);
}

TEST_CASE("RotorAnalysis::march: the observer sees every step, can stop the march, and can take the rows",
          "[unit]") {
  const RotorModel m = seedBeam(50.0, true);
  const AnalysisResult full = RotorAnalysis(m, transient(0.05, 5)).march();
  REQUIRE(full.ok);
  const ChannelTable& tip = full["tip"];
  REQUIRE(tip.rows() == 11);  // t = 0 and every 5th of 50 steps
  CHECK(tip.at(10, "time_s") == Approx(0.05));

  // An observer that takes the rows (keep_channel_rows = false) gets exactly the rows of the full result.
  AnalysisSettings s = transient(0.05, 5);
  s.keep_channel_rows = false;
  std::vector<double> taken;
  long calls = 0;
  Eigen::VectorXd last_rate;
  const AnalysisResult streamed = RotorAnalysis(m, s).march([&](const AnalysisProgress& p) {
    ++calls;
    last_rate = *p.xdot;
    const ChannelTable& t = (*p.result)["tip"];
    taken.insert(taken.end(), t.data().begin(), t.data().end());
    return true;
  });
  REQUIRE(streamed.ok);
  CHECK(calls == 50);
  CHECK(taken == tip.data());
  CHECK(last_rate.size() == full.statistics.unknowns);
  CHECK(last_rate.cwiseAbs().maxCoeff() > 0.0);  // the beam moves

  // Stopping after step 20: not ok, says why, and keeps the rows up to there.
  const AnalysisResult stopped =
      RotorAnalysis(m, transient(0.05, 5)).march([](const AnalysisProgress& p) { return p.step < 20; });
  CHECK_FALSE(stopped.ok);
  CHECK_THAT(stopped.reason, Catch::Matchers::Contains("stopped by the observer"));
  CHECK(stopped["tip"].rows() == 5);  // t = 0, 5, 10, 15, 20 steps
  for (std::size_t i = 0; i < 5; ++i) CHECK(stopped["tip"].at(i, "u3_m") == tip.at(i, "u3_m"));
}
