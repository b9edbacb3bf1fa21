#include "dem/size_distribution.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numeric>

namespace proppant::dem {

namespace {
struct Sieve { int mesh; double mm; };
constexpr Sieve kSieves[] = {{8, 2.380}, {10, 2.000}, {12, 1.680}, {16, 1.190}, {20, 0.841},
                             {25, 0.707}, {30, 0.595}, {35, 0.500}, {40, 0.420}, {45, 0.354},
                             {50, 0.297}, {60, 0.250}, {70, 0.210}, {80, 0.177}, {100, 0.149},
                             {120, 0.125}, {140, 0.105}, {200, 0.074}};

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

bool parse_int(const std::string& s, int& v) {
  const auto t = trim(s);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc{} && r.ptr == t.data() + t.size();
}

bool parse_double(const std::string& s, double& v) {
  const auto t = trim(s);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc{} && r.ptr == t.data() + t.size() && std::isfinite(v);
}

std::string known_meshes() {
  std::string s;
  for (const auto& k : kSieves) {
    if (!s.empty()) s += ", ";
    s += std::to_string(k.mesh);
  }
  return s;
}

SizeParse fail(const std::string& msg) { return {std::nullopt, msg}; }
}  // namespace

std::optional<double> sieve_opening(int mesh) {
  for (const auto& k : kSieves)
    if (k.mesh == mesh) return k.mm * 1e-3;
  return std::nullopt;
}

SizeDistribution SizeDistribution::monodisperse(double d) {
  SizeDistribution s;
  s.kind_ = Kind::mono;
  s.d_ = {d};
  s.p_ = {1};
  return s;
}

SizeDistribution SizeDistribution::uniform_range(double d_min, double d_max) {
  SizeDistribution s;
  s.kind_ = Kind::range;
  s.d_ = {std::min(d_min, d_max), std::max(d_min, d_max)};
  return s;
}

SizeDistribution SizeDistribution::mass_fractions(std::vector<double> d, std::vector<double> w) {
  // Number fraction of class k is proportional to w_k / d_k^3 (each particle of class k has
  // mass proportional to d_k^3).
  SizeDistribution s;
  s.kind_ = Kind::list;
  s.d_ = std::move(d);
  s.p_.resize(w.size());
  double sum = 0;
  for (std::size_t k = 0; k < w.size(); ++k) sum += s.p_[k] = w[k] / (s.d_[k] * s.d_[k] * s.d_[k]);
  for (auto& p : s.p_) p /= sum;
  return s;
}

double SizeDistribution::min_diameter() const { return *std::min_element(d_.begin(), d_.end()); }
double SizeDistribution::max_diameter() const { return *std::max_element(d_.begin(), d_.end()); }

double SizeDistribution::mean_cube() const {
  switch (kind_) {
    case Kind::mono: return d_[0] * d_[0] * d_[0];
    case Kind::range: {
      const double a = d_[0], b = d_[1];
      if (b - a < 1e-15) return a * a * a;
      return (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a));
    }
    case Kind::list: {
      double m = 0;
      for (std::size_t k = 0; k < d_.size(); ++k) m += p_[k] * d_[k] * d_[k] * d_[k];
      return m;
    }
  }
  return 0;
}

double SizeDistribution::sample(double u) const {
  switch (kind_) {
    case Kind::mono: return d_[0];
    case Kind::range: return d_[0] + u * (d_[1] - d_[0]);
    case Kind::list: {
      double c = 0;
      for (std::size_t k = 0; k < d_.size(); ++k) {
        c += p_[k];
        if (u < c) return d_[k];
      }
      return d_.back();
    }
  }
  return d_[0];
}

SizeParse parse_size_distribution(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return fail("size: empty; expected e.g. \"30/70\", \"40\", \"10:0.5,40:0.5\" or \"0.65mm\"");
  const auto mesh_or_error = [](const std::string& s, double& d, std::string& err) {
    int m = 0;
    if (!parse_int(s, m)) {
      err = std::string("'").append(trim(s)).append("' is not a mesh number");
      return false;
    }
    auto o = sieve_opening(m);
    if (!o) { err = "mesh " + std::to_string(m) + " is not in the US sieve table (" + known_meshes() + ")"; return false; }
    d = *o;
    return true;
  };
  std::string err;
  if (t.size() > 2 && t.substr(t.size() - 2) == "mm") {
    double d = 0;
    if (!parse_double(t.substr(0, t.size() - 2), d) || d <= 0)
      return fail("size: '" + t + "' is not a positive diameter in mm");
    return {SizeDistribution::monodisperse(d * 1e-3), ""};
  }
  if (auto slash = t.find('/'); slash != std::string::npos) {
    double a = 0, b = 0;
    if (!mesh_or_error(t.substr(0, slash), a, err) || !mesh_or_error(t.substr(slash + 1), b, err))
      return fail("size: mesh range '" + t + "': " + err);
    if (a <= b) return fail("size: mesh range '" + t + "': the first mesh must be the coarser (smaller number), e.g. 30/70");
    return {SizeDistribution::uniform_range(b, a), ""};
  }
  if (t.find(':') != std::string::npos) {
    std::vector<double> d, w;
    std::size_t b = 0;
    while (b <= t.size()) {
      std::size_t e = t.find(',', b);
      if (e == std::string::npos) e = t.size();
      const std::string item = t.substr(b, e - b);
      const auto colon = item.find(':');
      double dk = 0, wk = 0;
      if (colon == std::string::npos) return fail("size: '" + trim(item) + "' should be mesh:mass_fraction");
      if (!mesh_or_error(item.substr(0, colon), dk, err)) return fail("size: " + err);
      if (!parse_double(item.substr(colon + 1), wk) || wk <= 0)
        return fail("size: mass fraction '" + trim(item.substr(colon + 1)) + "' is not a positive number");
      if (std::find(d.begin(), d.end(), dk) != d.end()) return fail("size: mesh listed twice in '" + t + "'");
      d.push_back(dk);
      w.push_back(wk);
      b = e + 1;
    }
    const double sum = std::accumulate(w.begin(), w.end(), 0.0);
    if (std::abs(sum - 1) > 1e-3)
      return fail("size: mass fractions in '" + t + "' sum to " + std::to_string(sum) + ", expected 1");
    return {SizeDistribution::mass_fractions(d, w), ""};
  }
  int m = 0;
  if (parse_int(t, m)) {
    double d = 0;
    if (!mesh_or_error(t, d, err)) return fail("size: " + err);
    return {SizeDistribution::monodisperse(d), ""};
  }
  double d = 0;
  if (parse_double(t, d) && d > 0) return {SizeDistribution::monodisperse(d), ""};
  return fail("size: cannot read '" + t + "'; expected e.g. \"30/70\", \"40\", \"10:0.5,40:0.5\" or \"0.65mm\"");
}

}  // namespace proppant::dem
