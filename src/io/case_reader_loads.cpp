// loads: point loads (at tip, root or a station) and distributed load tables (r_m x psi_deg grids).
#include "case_reader_detail.hpp"

#include <algorithm>
#include <array>

#include "rotorsim/core/errors.hpp"

namespace rotorsim::case_reader_detail {

PointLoad Reader::readPointLoad(const MapView& m, const BeamRange& beam) const {
  PointLoad p;
  const Tree& at = *m.get("at");
  const std::string ap = m.at("at");
  const std::string expected = "tip, root or {r_m: x} with x in " + beam.text();
  if (at.kind == Tree::Kind::Map) {
    const MapView am = map(at, ap, {"r_m"});
    const Tree& rn = am.need("r_m", expected);
    p.at = PointLoad::At::Station;
    p.r_m = number(rn, am.at("r_m"));
    if (!beam.contains(p.r_m))
      fail(rn, am.at("r_m"), "out of range: " + escapeText(rn.text, 60), "r_m in " + beam.text());
  } else if (at.kind == Tree::Kind::Scalar) {
    const std::string where = choice(at, ap, {"tip", "root"});
    p.at = where == "tip" ? PointLoad::At::Tip : PointLoad::At::Root;
    p.r_m = where == "tip" ? beam.r1 : beam.r0;
  } else {
    fail(at, ap, "wrong type: got " + describe(at), expected);
  }
  p.frame = frame(m);
  if (const Tree* n = m.get("force_N")) {
    const auto v = numbers(*n, m.at("force_N"), 3);
    p.force_N = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (const Tree* n = m.get("moment_Nm")) {
    const auto v = numbers(*n, m.at("moment_Nm"), 3);
    p.moment_Nm = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (const Tree* n = m.get("time_function")) p.time_function = timeFunction(*n, m.at("time_function"));
  return p;
}

DistributedLoad Reader::readDistributed(const Tree& t, const std::string& path, const BeamRange& beam) const {
  const MapView m = map(t, path, {"file", "frame", "time_function"});
  DistributedLoad d;
  const Tree& file_node = m.need("file", "file: a CSV with columns r_m, [psi_deg,] fx_N_m ... mz_Nm_m");
  const std::vector<std::string> value_cols = {"fx_N_m", "fy_N_m", "fz_N_m", "mx_Nm_m", "my_Nm_m", "mz_Nm_m"};
  std::vector<std::string> allowed = {"r_m", "psi_deg", "lift_N_m", "drag_N_m", "moment_Nm_m"};
  allowed.insert(allowed.end(), value_cols.begin(), value_cols.end());
  d.frame = frame(m);
  if (const Tree* n = m.get("time_function")) d.time_function = timeFunction(*n, m.at("time_function"));
  // Every error in the table file names the key that named it too (inTable).
  return inTable(file_node, m.at("file"), [&] {
    const CsvTable tab = table(file_node, m.at("file"), allowed, {"r_m"});
    d.file = tab.file;

    const auto col = [&](const std::string& name) { return tab.column(name); };
    const int ir = col("r_m"), ipsi = col("psi_deg");
    std::array<int, 6> iv{};
    for (std::size_t k = 0; k < 6; ++k) iv[k] = col(value_cols[k]);
    // Prescribed airloads (seed §V.B): lift (normal, +B3), drag (toward the trailing edge, −B2) and pitching
    // moment (nose up, +B1) per length, in the deformed section frame: a follower load.
    const int il = col("lift_N_m"), id = col("drag_N_m"), im = col("moment_Nm_m");
    const bool airloads = il >= 0 || id >= 0 || im >= 0;
    if (airloads) {
      for (std::size_t k = 0; k < 6; ++k)
        if (iv[k] >= 0)
          fail(file_node, m.at("file"),
               "table '" + escapeText(tab.file) +
                   "' mixes airload columns (lift_N_m, drag_N_m, moment_Nm_m) with " + value_cols[k],
               "either lift/drag/moment columns or fx..mz columns");
      if (m.get("frame") && d.frame != LoadFrame::B)
        fail(*m.get("frame"), m.at("frame"), "airload columns are section loads",
             "frame: B (or leave it out)");
      d.frame = LoadFrame::B;
    }
    const auto cell = [&](std::size_t row, int c) { return tab.rows[row][static_cast<std::size_t>(c)]; };
    const auto cell_col = [&](std::size_t row, int c) {
      return tab.cell_cols[row][static_cast<std::size_t>(c)];
    };

    std::vector<double> rs, psis;
    for (std::size_t i = 0; i < tab.rows.size(); ++i) {
      const double r = cell(i, ir);
      if (!beam.contains(r))
        throw InputError(tab.file, tab.row_lines[i], cell_col(i, ir), "r_m", "out of range: " + fmt(r),
                         "r_m in " + beam.text());
      rs.push_back(r);
      if (ipsi >= 0) {
        const double p = cell(i, ipsi);
        if (!(p >= 0.0 && p < 360.0))
          throw InputError(tab.file, tab.row_lines[i], cell_col(i, ipsi), "psi_deg",
                           "out of range: " + fmt(p),
                           "psi_deg in [0, 360) (the table is periodic in azimuth; leave out the 360 row)");
        psis.push_back(p);
      }
    }
    std::sort(rs.begin(), rs.end());
    rs.erase(std::unique(rs.begin(), rs.end()), rs.end());
    std::sort(psis.begin(), psis.end());
    psis.erase(std::unique(psis.begin(), psis.end()), psis.end());
    const std::size_t npsi = ipsi >= 0 ? psis.size() : 1;

    std::vector<long> row_of(rs.size() * npsi, -1);
    for (std::size_t i = 0; i < tab.rows.size(); ++i) {
      const std::size_t jr =
          static_cast<std::size_t>(std::lower_bound(rs.begin(), rs.end(), cell(i, ir)) - rs.begin());
      const std::size_t jp =
          ipsi >= 0 ? static_cast<std::size_t>(std::lower_bound(psis.begin(), psis.end(), cell(i, ipsi)) -
                                               psis.begin())
                    : 0;
      long& slot = row_of[jr * npsi + jp];
      if (slot >= 0)
        throw InputError(tab.file, tab.row_lines[i], 1, ipsi >= 0 ? "psi_deg" : "r_m",
                         "duplicate row for r_m = " + fmt(cell(i, ir)) +
                             (ipsi >= 0 ? ", psi_deg = " + fmt(cell(i, ipsi)) : std::string()) +
                             " (first at line " +
                             std::to_string(tab.row_lines[static_cast<std::size_t>(slot)]) + ")",
                         "one row per r_m" + std::string(ipsi >= 0 ? " and psi_deg" : ""));
      slot = static_cast<long>(i);
    }
    for (std::size_t jr = 0; jr < rs.size(); ++jr)
      for (std::size_t jp = 0; jp < npsi; ++jp)
        if (row_of[jr * npsi + jp] < 0)
          fail(file_node, m.at("file"),
               "table '" + escapeText(tab.file) + "' has no row for r_m = " + fmt(rs[jr]) +
                   ", psi_deg = " + fmt(psis[jp]),
               "rows forming a full r_m x psi_deg grid (" + std::to_string(rs.size()) + " x " +
                   std::to_string(psis.size()) + " rows)");

    d.r_m = rs;
    for (double p : psis) d.psi_rad.push_back(p * kDegToRad);
    d.values.resize(rs.size() * npsi);
    for (std::size_t k = 0; k < d.values.size(); ++k) {
      const std::size_t row = static_cast<std::size_t>(row_of[k]);
      for (std::size_t q = 0; q < 6; ++q)
        d.values[k](static_cast<int>(q)) = iv[q] >= 0 ? cell(row, iv[q]) : 0.0;
      if (airloads) {
        d.values[k](1) = id >= 0 ? -cell(row, id) : 0.0;
        d.values[k](2) = il >= 0 ? cell(row, il) : 0.0;
        d.values[k](3) = im >= 0 ? cell(row, im) : 0.0;
      }
    }
    return d;
  });
}

void Reader::readLoads(const Tree& t, const std::string& path, const BeamRange& beam, CaseSpec& c) const {
  const Tree& items = list(t, path, "a list of loads: {at: ..., force_N: ...} or {distributed: {file: ...}}");
  for (std::size_t i = 0; i < items.items.size(); ++i) {
    const std::string ip = indexed(path, i);
    const Tree& item = items.items[i];
    if (item.kind == Tree::Kind::Map && item.find("distributed")) {
      const MapView m = map(item, ip, {"distributed"});
      c.distributed_loads.push_back(readDistributed(*m.get("distributed"), m.at("distributed"), beam));
    } else {
      const MapView m =
          map(item, ip, {"at", "frame", "force_N", "moment_Nm", "time_function", "distributed"});
      m.need("at", "at: tip | root | {r_m: x} for a point load, or distributed: {file: ...}");
      c.point_loads.push_back(readPointLoad(m, beam));
    }
  }
}

}  // namespace rotorsim::case_reader_detail
