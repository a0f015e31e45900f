// External trajectory CSV reading and writing.
#include "common/trajectory_csv.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/atomic_output.h"
#include "common/csv_table.h"
#include "common/error.h"
#include "common/format.h"
#include "common/smooth_derivative.h"

namespace flexstress {
namespace {

Eigen::VectorXd ParseNumbers(const std::string& file, const std::string& key, const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (*end != '\0') throw InputError(file + ": header '" + key + "': '" + tok + "' is not a number");
    v.push_back(x);
  }
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<long>(v.size()));
}

// Which of `names` are columns: all (true), none (false); some is an error naming the first missing.
bool AllOrNone(const CsvTable& csv, const std::vector<std::string>& names, const std::string& derivable) {
  std::string present, missing;
  for (const auto& name : names) {
    std::string& list = csv.Column(name) >= 0 ? present : missing;
    if (list.empty()) list = name;
  }
  if (missing.empty()) return true;
  if (present.empty()) return false;
  throw InputError(csv.file + ": missing column '" + missing + "' (column '" + present + "' is present: give all of " +
                   names.front() + ".." + names.back() + ", or none of them to have " + derivable + ")");
}

}  // namespace

TrajectoryData ReadTrajectoryCsv(const std::string& path) {
  const CsvTable csv = ReadCsvTable(path);
  const std::string magic = csv.Meta(kTrajectoryCsvMagic);
  if (magic.empty()) {
    throw InputError(path + ": first header must be '# " + std::string(kTrajectoryCsvMagic) + ": 1'");
  }
  if (magic != std::to_string(kTrajectoryCsvVersion)) {
    throw InputError(path + ": layout version is " + magic + ", this build reads version " +
                     std::to_string(kTrajectoryCsvVersion));
  }
  for (const char* key : {"body", "fingerprint"}) {
    if (!csv.HasMeta(key)) throw InputError(path + ": missing header line '# " + std::string(key) + ": ...'");
  }
  TrajectoryData t;
  t.motion = csv.Meta("motion", "spatial");
  // The layout is SI only; a units line, when given, must say so (flexstress-sim writes one).
  if (csv.HasMeta("units") && csv.Meta("units").rfind("SI", 0) != 0) {
    throw InputError(path + ": header 'units: " + csv.Meta("units") + "': the layout is SI only (m, s, rad, N, N m; "
                     "modal coordinates in sqrt(kg) m; docs/file-formats.md §6.2): convert the data and write "
                     "'# units: SI'");
  }
  const std::string stiffened = csv.Meta("stiffened", "0");
  if (stiffened != "0" && stiffened != "1") throw InputError(path + ": header 'stiffened' must be 0 or 1, got '" + stiffened + "'");
  const long n = csv.values.rows();
  t.time_s = csv.values.col(csv.RequireColumn("t_s"));
  BodyTrajectory b;
  b.name = csv.Meta("body");
  b.fingerprint = csv.Meta("fingerprint");
  b.stiffened = stiffened == "1";
  auto vec3 = [&](const std::string& base) {
    Eigen::MatrixXd m(n, 3);
    for (int k = 0; k < 3; ++k) m.col(k) = csv.values.col(csv.RequireColumn(base + "_" + "xyz"[k]));
    return m;
  };
  b.rdd = vec3("rdd");
  b.w = vec3("w");
  const bool have_wd = AllOrNone(csv, {"wd_x", "wd_y", "wd_z"}, "wd derived from w");
  if (have_wd) b.wd = vec3("wd");
  b.g = vec3("g");
  int m = 0;
  while (csv.Column("a_" + std::to_string(m + 1)) >= 0) ++m;
  auto names = [&](const std::string& base) {
    std::vector<std::string> v;
    for (int i = 1; i <= m; ++i) v.push_back(base + "_" + std::to_string(i));
    return v;
  };
  const bool have_ad = m == 0 || AllOrNone(csv, names("ad"), "ad derived from a");
  const bool have_add = m == 0 || AllOrNone(csv, names("add"), "add derived from " + std::string(have_ad ? "ad" : "a"));
  b.a.resize(n, m);
  b.ad.resize(n, m);
  b.add.resize(n, m);
  for (int i = 0; i < m; ++i) {
    const std::string s = std::to_string(i + 1);
    b.a.col(i) = csv.values.col(csv.RequireColumn("a_" + s));
    if (have_ad) b.ad.col(i) = csv.values.col(csv.RequireColumn("ad_" + s));
    if (have_add) b.add.col(i) = csv.values.col(csv.RequireColumn("add_" + s));
  }
  if (m > 0 && b.fingerprint.empty()) {
    throw InputError(path + ": header 'fingerprint' is empty, but the body has " + std::to_string(m) +
                     " modal columns a_1..a_" + std::to_string(m) + ": copy the fingerprint of the modes file "
                     "(h5dump -a /fingerprint modes.h5)");
  }
  b.damping_ratio = csv.HasMeta("damping_ratio") ? ParseNumbers(path, "damping_ratio", csv.Meta("damping_ratio"))
                                                 : Eigen::VectorXd::Zero(m);
  if (b.damping_ratio.size() != m) {
    throw InputError(path + ": header 'damping_ratio' has " + std::to_string(b.damping_ratio.size()) +
                     " values, but there are " + std::to_string(m) + " modal columns a_1..a_" + std::to_string(m));
  }
  b.omega_rad_s = csv.HasMeta("omega_rad_s") ? ParseNumbers(path, "omega_rad_s", csv.Meta("omega_rad_s"))
                                             : Eigen::VectorXd::Zero(m);
  if (b.omega_rad_s.size() != m) throw InputError(path + ": header 'omega_rad_s' needs " + std::to_string(m) + " values");
  for (const auto& [key, value] : csv.meta) {
    if (key != "attachment") continue;
    // "# attachment: NAME node=ID"
    std::istringstream in(value);
    std::string name, node;
    in >> name >> node;
    if (name.empty() || node.rfind("node=", 0) != 0) {
      throw InputError(path + ": header 'attachment: " + value + "' must read 'attachment: NAME node=ID'");
    }
    Attachment a;
    a.name = name;
    try {
      a.node_id = std::stoll(node.substr(5));
    } catch (const std::exception&) {
      throw InputError(path + ": header 'attachment: " + value + "': node id '" + node.substr(5) + "' is not an integer");
    }
    a.force_N.resize(n, 3);
    a.moment_Nm = Eigen::MatrixXd::Zero(n, 3);
    for (int k = 0; k < 3; ++k) {
      a.force_N.col(k) = csv.values.col(csv.RequireColumn(name + "/f" + "xyz"[k]));
      const int mc = csv.Column(name + "/m" + "xyz"[k]);
      if (mc >= 0) a.moment_Nm.col(k) = csv.values.col(mc);
    }
    b.attachments.push_back(std::move(a));
  }
  DeriveMissingRates(t.time_s, path, "columns", !have_wd, !have_ad, !have_add, &b);
  t.bodies.push_back(std::move(b));
  ValidateTrajectory(t, path);
  return t;
}

void DeriveMissingRates(const Eigen::VectorXd& time_s, const std::string& file, const std::string& missing, bool derive_wd,
                        bool derive_ad, bool derive_add, BodyTrajectory* body) {
  BodyTrajectory& b = *body;
  const int m = b.n_modes();
  derive_ad = derive_ad && m > 0;
  derive_add = derive_add && m > 0;
  if (!derive_wd && !derive_ad && !derive_add) return;
  const std::string where = file + ": body '" + b.name + "': ";
  const bool add_from_ad = derive_add && !derive_ad;
  std::string absent, derived;
  auto note = [](std::string& list, const std::string& text) { list += (list.empty() ? "" : ", ") + text; };
  auto modes = [m](const std::string& base) {
    return m == 1 ? base + "_1" : base + "_1.." + base + "_" + std::to_string(m);
  };
  const bool columns = missing == "columns";
  if (derive_wd) {
    note(absent, columns ? "wd_x, wd_y, wd_z" : "wd");
    note(derived, "wd from w");
  }
  if (derive_ad) {
    note(absent, columns ? modes("ad") : "ad");
    note(derived, "ad from a");
  }
  if (derive_add) {
    note(absent, columns ? modes("add") : "add");
    note(derived, add_from_ad ? "add from ad" : "add from a (second derivative)");
  }
  try {
    if (derive_wd) b.wd = DerivativeInTime(time_s, b.w);
    if (derive_ad) b.ad = DerivativeInTime(time_s, b.a);
    if (derive_add) b.add = add_from_ad ? DerivativeInTime(time_s, b.ad) : SecondDerivativeInTime(time_s, b.a);
  } catch (const InputError& e) {
    throw InputError(where + missing + " " + absent + " absent, and they cannot be derived: " + e.what());
  }
  // How well the grid resolves the body's highest mode (the fastest signal of a modal trajectory).
  double h_max = 0;
  for (long k = 1; k < time_s.size(); ++k) h_max = std::max(h_max, time_s[k] - time_s[k - 1]);
  std::string accuracy = "the largest time step is " + FormatNumber(h_max, "%.3g") + " s";
  const double omega_max = m > 0 ? b.omega_rad_s.cwiseAbs().maxCoeff() : 0.0;
  if ((derive_ad || derive_add) && omega_max > 0) {
    const double n_per_period = 2.0 * 3.14159265358979323846 / (omega_max * h_max);
    accuracy += ", " + FormatNumber(n_per_period, "%.3g") + " samples per period at the highest modal frequency (" +
                FormatNumber(omega_max, "%.5g") + " rad/s): relative error at most " +
                FormatNumber(DerivativeErrorBound(1, n_per_period), "%.1e") + " in a first derivative and " +
                FormatNumber(DerivativeErrorBound(2, n_per_period), "%.1e") + " in a second at that frequency";
  } else {
    accuracy += "; at N samples per period of a signal the relative error is at most (2 pi/N)^5 in a first derivative "
                "and 2 (2 pi/N)^4 in a second";
  }
  // Printed even with -q, as recover's other warnings: the stresses rest on derived data.
  std::fprintf(stderr, "flexstress-recover: warning: %s%s %s absent: derived %s by %s; %s\n", where.c_str(),
               missing.c_str(), absent.c_str(), derived.c_str(), kDerivativeScheme, accuracy.c_str());
}

void WriteTrajectoryCsv(const std::string& path, const TrajectoryData& t, const std::string& body) {
  const BodyTrajectory& b = t.Body(body, path);
  if (b.nodal_beam()) {
    throw InputError("--csv " + body + "=" + path + ": body '" + body + "' is a nodal beam; the CSV layout holds the "
                     "body-frame terms of a modal or rigid body only (its node states are in the HDF5 trajectory)");
  }
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path());
    f << "# " << kTrajectoryCsvMagic << ": " << kTrajectoryCsvVersion << "\n";
    f << "# body: " << b.name << "\n# fingerprint: " << b.fingerprint << "\n# motion: " << t.motion << "\n";
    f << "# units: SI (m, s, rad, N, N m); modal coordinates in sqrt(kg) m; all vectors in the body frame\n";
    if (b.stiffened) f << "# stiffened: 1\n";
    f << "# damping_ratio:";
    char buf[40];
    for (long i = 0; i < b.damping_ratio.size(); ++i) {
      std::snprintf(buf, sizeof buf, " %.17g", b.damping_ratio[i]);
      f << buf;
    }
    f << "\n# omega_rad_s:";
    for (long i = 0; i < b.omega_rad_s.size(); ++i) {
      std::snprintf(buf, sizeof buf, " %.17g", b.omega_rad_s[i]);
      f << buf;
    }
    f << "\n";
    for (const auto& a : b.attachments) f << "# attachment: " << a.name << " node=" << a.node_id << "\n";
    f << "t_s";
    for (const char* base : {"rdd", "w", "wd", "g"}) {
      for (char c : std::string("xyz")) f << "," << base << "_" << c;
    }
    const int m = b.n_modes();
    for (const char* base : {"a", "ad", "add"}) {
      for (int i = 1; i <= m; ++i) f << "," << base << "_" << i;
    }
    for (const auto& a : b.attachments) {
      for (char c : std::string("xyz")) f << "," << a.name << "/f" << c;
      for (char c : std::string("xyz")) f << "," << a.name << "/m" << c;
    }
    f << "\n";
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.17g", v);
      f << buf;
    };
    for (long k = 0; k < t.time_s.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.17g", t.time_s[k]);
      f << buf;
      for (const Eigen::MatrixXd* v : {&b.rdd, &b.w, &b.wd, &b.g}) {
        for (int c = 0; c < 3; ++c) put((*v)(k, c));
      }
      for (const Eigen::MatrixXd* v : {&b.a, &b.ad, &b.add}) {
        for (int i = 0; i < m; ++i) put((*v)(k, i));
      }
      for (const auto& a : b.attachments) {
        for (int c = 0; c < 3; ++c) put(a.force_N(k, c));
        for (int c = 0; c < 3; ++c) put(a.moment_Nm(k, c));
      }
      f << "\n";
    }
    f.close();
    if (!f) throw InputError(path + ": write failed");
  }
  out.Commit();
}

}  // namespace flexstress
