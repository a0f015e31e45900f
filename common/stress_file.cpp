// Stress file (HDF5 and CSV) writing and reading.
#include "common/stress_file.h"

#include <cstdio>
#include <fstream>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/h5_file.h"

namespace flexstress {

void WriteStressFile(const std::string& path, const StressData& d, const Provenance& p) {
  AtomicOutput out(path);
  {
    H5Writer w(out.temp_path());
    WriteHeader(w, kStressSchema, kStressSchemaVersion, p);
    w.Vector("/time_s", d.time_s, "s");
    w.Strings("/points", d.points);
    w.Strings("/point_bodies", d.point_bodies);
    w.Strings("/point_quantities", d.point_quantities);
    w.Strings("/methods", d.methods);
    for (size_t k = 0; k < d.methods.size(); ++k) {
      w.Group("/" + d.methods[k]);
      w.Matrix("/" + d.methods[k] + "/stress_Pa", d.stress_Pa[k], "Pa");
    }
    if (!d.point_locations.empty()) w.Strings("/point_locations", d.point_locations);
    if (!d.residual_bodies.empty()) {
      w.Group("/equilibrium");
      w.Strings("/equilibrium/bodies", d.residual_bodies);
      w.Matrix("/equilibrium/residual", d.residual, "1");
    }
    if (d.mam_mdm_max_Pa.size() > 0) {
      w.Group("/mam_mdm");
      w.Vector("/mam_mdm/max_abs_difference_Pa", d.mam_mdm_max_Pa, "Pa");
      w.Vector("/mam_mdm/time_s", d.mam_mdm_time_s, "s");
      w.Vector("/mam_mdm/mam_range_Pa", d.mam_range_Pa, "Pa");
    }
    if (!d.hotspots.point.empty()) {
      w.Group("/hotspots");
      w.Attr("/hotspots", "criterion", d.hotspots.criterion);
      w.Attr("/hotspots", "method", d.hotspots.method);
      w.Ints("/hotspots/point_index", d.hotspots.point);
      w.Vector("/hotspots/peak_Pa", d.hotspots.peak_Pa, "Pa");
      w.Vector("/hotspots/time_s", d.hotspots.time_s, "s");
    }
    if (!d.fatigue.empty()) w.Group("/fatigue");
    for (const auto& f : d.fatigue) {
      const std::string g = "/fatigue/" + f.method;
      w.Group(g);
      w.Attr(g, "spec", f.spec);
      w.Vector(g + "/damage", f.damage, "1");
      w.Vector(g + "/max_range_Pa", f.max_range_Pa, "Pa");
      w.Vector(g + "/equivalent_range_Pa", f.equivalent_range_Pa, "Pa");
      w.Vector(g + "/cycles", f.cycles, "1");
    }
    w.Close();
  }
  out.Commit();
}

StressData ReadStressFile(const std::string& path) {
  H5Reader r(path);
  const std::int64_t version = r.RequireSchema(kStressSchema, kStressSchemaVersion, 1);
  StressData d;
  d.time_s = r.Vector("/time_s");
  d.points = r.Strings("/points");
  d.point_bodies = r.Strings("/point_bodies");
  if (version >= 2) {
    d.point_quantities = r.Strings("/point_quantities");
    if (d.point_quantities.size() != d.points.size()) r.Fail("/point_quantities", "one quantity per point expected");
  } else {
    d.point_quantities.assign(d.points.size(), "sxx");  // version 1: beam fibres only
  }
  d.methods = r.Strings("/methods");
  for (const auto& m : d.methods) {
    d.stress_Pa.push_back(
        r.Matrix("/" + m + (version >= 2 ? "/stress_Pa" : "/sxx_Pa"), d.time_s.size(), static_cast<long>(d.points.size())));
  }
  const long n_p = static_cast<long>(d.points.size());
  if (r.Exists("/point_locations")) {
    d.point_locations = r.Strings("/point_locations");
    if (static_cast<long>(d.point_locations.size()) != n_p) r.Fail("/point_locations", "one location per point expected");
  }
  if (r.Exists("/equilibrium")) {
    d.residual_bodies = r.Strings("/equilibrium/bodies");
    d.residual = r.Matrix("/equilibrium/residual", d.time_s.size(), static_cast<long>(d.residual_bodies.size()));
  }
  if (r.Exists("/mam_mdm")) {
    d.mam_mdm_max_Pa = r.Vector("/mam_mdm/max_abs_difference_Pa", n_p);
    d.mam_mdm_time_s = r.Vector("/mam_mdm/time_s", n_p);
    d.mam_range_Pa = r.Vector("/mam_mdm/mam_range_Pa", n_p);
  }
  if (r.Exists("/hotspots")) {
    d.hotspots.criterion = r.AttrString("/hotspots", "criterion");
    d.hotspots.method = r.AttrString("/hotspots", "method");
    d.hotspots.point = r.Ints("/hotspots/point_index");
    const long n_h = static_cast<long>(d.hotspots.point.size());
    for (auto k : d.hotspots.point) {
      if (k < 0 || k >= n_p) r.Fail("/hotspots/point_index", "index " + std::to_string(k) + " is not a point");
    }
    d.hotspots.peak_Pa = r.Vector("/hotspots/peak_Pa", n_h);
    d.hotspots.time_s = r.Vector("/hotspots/time_s", n_h);
  }
  if (r.Exists("/fatigue")) {
    for (const auto& m : r.Members("/fatigue")) {
      StressData::Fatigue f;
      const std::string g = "/fatigue/" + m;
      f.method = m;
      f.spec = r.AttrString(g, "spec");
      f.damage = r.Vector(g + "/damage", n_p);
      f.max_range_Pa = r.Vector(g + "/max_range_Pa", n_p);
      f.equivalent_range_Pa = r.Vector(g + "/equivalent_range_Pa", n_p);
      f.cycles = r.Vector(g + "/cycles", n_p);
      d.fatigue.push_back(f);
    }
  }
  return d;
}

void WriteStressCsv(const std::string& path, const StressData& d) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path());
    if (!f) throw InputError(path + ": cannot write");
    f << "t_s";
    for (size_t p = 0; p < d.points.size(); ++p) {
      for (const auto& m : d.methods) f << "," << d.points[p] << "/" << m << "/" << d.point_quantities[p];
    }
    f << "\n";
    char buf[32];
    for (long t = 0; t < d.time_s.size(); ++t) {
      std::snprintf(buf, sizeof buf, "%.9g", d.time_s[t]);
      f << buf;
      for (size_t p = 0; p < d.points.size(); ++p) {
        for (size_t m = 0; m < d.methods.size(); ++m) {
          std::snprintf(buf, sizeof buf, ",%.10g", d.stress_Pa[m](t, static_cast<long>(p)));
          f << buf;
        }
      }
      f << "\n";
    }
    f.close();
    if (!f) throw InputError(path + ": write failed");
  }
  out.Commit();
}

}  // namespace flexstress
