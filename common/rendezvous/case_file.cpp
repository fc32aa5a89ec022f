#include "rendezvous/case_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "math/units.hpp"

namespace gnc::rendezvous {

using nlohmann::json;

namespace {

constexpr double kPointConsistencyRad = 0.01;

// Field access with "<file>: <path>: <message>" errors.
class Reader {
 public:
  Reader(const json& j, std::string source, std::string path) : j_(j), source_(std::move(source)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    const std::string where = field.empty() ? path_ : (path_.empty() ? field : path_ + "." + field);
    throw CaseFileError(source_ + ": " + (where.empty() ? "" : where + ": ") + message);
  }

  void require_object() const {
    if (!j_.is_object()) fail("", "must be a JSON object");
  }

  void allow_only(std::initializer_list<const char*> keys) const {
    require_object();
    std::set<std::string> allowed(keys.begin(), keys.end());
    for (const auto& [k, v] : j_.items()) {
      if (!allowed.contains(k)) fail(k, "unknown field");
    }
  }

  bool has(const char* key) const { return j_.contains(key) && !j_.at(key).is_null(); }
  bool is_null(const char* key) const { return j_.contains(key) && j_.at(key).is_null(); }

  double number(const char* key) const {
    if (!has(key)) fail(key, "missing (a number is required)");
    return number_value(j_.at(key), key);
  }
  std::optional<double> optional_number(const char* key) const {
    if (!has(key)) return std::nullopt;
    return number_value(j_.at(key), key);
  }
  int integer(const char* key) const {
    const double v = number(key);
    if (v != std::floor(v) || std::abs(v) > 1e6) fail(key, "must be an integer");
    return int(v);
  }
  std::string string(const char* key) const {
    if (!has(key)) fail(key, "missing (a string is required)");
    if (!j_.at(key).is_string()) fail(key, "must be a string");
    return j_.at(key).get<std::string>();
  }
  std::optional<std::string> optional_string(const char* key) const {
    if (!has(key)) return std::nullopt;
    return string(key);
  }
  std::optional<bool> optional_bool(const char* key) const {
    if (!has(key)) return std::nullopt;
    if (!j_.at(key).is_boolean()) fail(key, "must be true or false");
    return j_.at(key).get<bool>();
  }
  Reader child(const char* key) const { return Reader(j_.at(key), source_, join(key)); }
  Reader element(const char* key, std::size_t i) const {
    return Reader(j_.at(key).at(i), source_, join(key) + "[" + std::to_string(i) + "]");
  }
  std::size_t array_size(const char* key, bool allow_empty = false) const {
    if (!has(key)) fail(key, "missing (an array is required)");
    if (!j_.at(key).is_array()) fail(key, "must be an array");
    if (!allow_empty && j_.at(key).empty()) fail(key, "must not be empty");
    return j_.at(key).size();
  }
  const json& raw(const char* key) const { return j_.at(key); }

  // Wrap a domain check so that its message names this field.
  template <class F>
  auto checked(const char* key, F&& f) const {
    try {
      return f();
    } catch (const std::invalid_argument& e) {
      fail(key, e.what());
    }
  }

 private:
  double number_value(const json& v, const char* key) const {
    if (!v.is_number()) fail(key, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "must be finite");
    return d;
  }
  std::string join(const char* key) const { return path_.empty() ? std::string(key) : path_ + "." + key; }

  const json& j_;
  std::string source_;
  std::string path_;
};

Components components_of(const Reader& r, const char* key, Components fallback) {
  const auto text = r.optional_string(key);
  if (!text) return fallback;
  return r.checked(key, [&] { return parse_components(*text); });
}

OrbitWindow parse_window(const Reader& w, Components fallback) {
  w.allow_only({"rev", "rev_first", "rev_last", "u_from_deg", "u_to_deg", "components"});
  OrbitWindow win;
  if (w.has("rev")) {
    if (w.has("rev_first") || w.has("rev_last")) w.fail("rev", "give either rev or rev_first/rev_last");
    win.revolution_first = win.revolution_last = w.integer("rev");
  } else {
    win.revolution_first = w.integer("rev_first");
    win.revolution_last = w.integer("rev_last");
  }
  if (win.revolution_first < 1) w.fail("rev", "revolutions count from 1");
  if (win.revolution_last < win.revolution_first) w.fail("rev_last", "must be >= rev_first");
  const double from = w.number("u_from_deg");
  const double to = w.number("u_to_deg");
  if (from < 0.0 || to > 360.0 || to < from) w.fail("u_from_deg", "need 0 <= u_from_deg <= u_to_deg <= 360");
  win.u_from_rad = math::deg_to_rad(from);
  win.u_to_rad = math::deg_to_rad(to);
  win.components = components_of(w, "components", fallback);
  return win;
}

std::vector<OrbitWindow> parse_windows(const Reader& r, const char* key, Components fallback) {
  std::vector<OrbitWindow> out;
  const std::size_t n = r.array_size(key);
  for (std::size_t i = 0; i < n; ++i) out.push_back(parse_window(r.element(key, i), fallback));
  return out;
}

double grid_step(const Reader& r) {
  const double step = r.number("grid_step_deg");
  if (step <= 0.0 || step > 90.0) r.fail("grid_step_deg", "must be within (0, 90] deg");
  return math::deg_to_rad(step);
}

}  // namespace

CaseMode parse_case_mode(const std::string& text) {
  if (text == "coplanar") return CaseMode::coplanar;
  if (text == "coplanar_tn") return CaseMode::coplanar_tn;
  if (text == "noncoplanar") return CaseMode::noncoplanar;
  throw std::invalid_argument("unknown mode \"" + text + "\" (use coplanar, coplanar_tn or noncoplanar)");
}

std::string to_string(CaseMode mode) {
  switch (mode) {
    case CaseMode::coplanar: return "coplanar";
    case CaseMode::coplanar_tn: return "coplanar_tn";
    case CaseMode::noncoplanar: return "noncoplanar";
  }
  return "coplanar";
}

Components default_point_components(CaseMode mode) {
  return mode == CaseMode::coplanar_tn ? Components{true, true, false} : Components{true, false, false};
}

Components default_optimum_components(CaseMode mode) {
  switch (mode) {
    case CaseMode::coplanar: return {true, false, false};
    case CaseMode::coplanar_tn: return {true, true, false};
    case CaseMode::noncoplanar: return {true, false, true};
  }
  return {};
}

RendezvousCase parse_case(const json& j, const std::string& source) {
  const Reader r(j, source, "");
  r.allow_only({"name", "orbit", "rendezvous", "B", "mode", "kappa", "points", "reference", "search", "split",
                "optimum", "propagation", "vehicle", "seed", "notes"});
  RendezvousCase c;
  c.source = source;
  c.name = r.optional_string("name").value_or(source);

  // Orbit.
  if (!r.has("orbit")) r.fail("orbit", "missing (give alt_km or n_rad_s, and incl_deg)");
  {
    const Reader o = r.child("orbit");
    o.allow_only({"alt_km", "n_rad_s", "incl_deg"});
    const double incl = math::deg_to_rad(o.optional_number("incl_deg").value_or(51.6));
    if (o.has("alt_km") == o.has("n_rad_s")) o.fail("", "give exactly one of alt_km and n_rad_s");
    if (o.has("alt_km")) {
      const double alt = o.number("alt_km");
      c.orbit = o.checked("alt_km", [&] { return orbit_from_altitude(alt * 1e3, incl); });
    } else {
      const double n = o.number("n_rad_s");
      c.orbit = o.checked("n_rad_s", [&] { return orbit_from_mean_motion(n, incl); });
    }
  }
  if (r.has("rendezvous")) {
    const Reader p = r.child("rendezvous");
    p.allow_only({"rev", "u_deg"});
    RendezvousPoint rdv{p.integer("rev"), math::deg_to_rad(p.number("u_deg"))};
    if (rdv.revolution < 1) p.fail("rev", "revolutions count from 1");
    if (rdv.u_rad < 0.0 || rdv.u_rad >= math::kTwoPi) p.fail("u_deg", "must be within [0, 360)");
    c.rendezvous = rdv;
  }

  // Deviation vector.
  {
    const std::size_t n = r.array_size("B");
    if (n != 4 && n != 6) r.fail("B", "must have 4 (coplanar) or 6 components, got " + std::to_string(n));
    c.b.resize(Eigen::Index(n));
    for (std::size_t i = 0; i < n; ++i) {
      const json& v = r.raw("B").at(i);
      if (!v.is_number() || !std::isfinite(v.get<double>())) {
        r.fail("B", "component " + std::to_string(i + 1) + " must be a finite number");
      }
      c.b[Eigen::Index(i)] = v.get<double>();
    }
  }
  c.mode = r.checked("mode", [&] { return parse_case_mode(r.optional_string("mode").value_or("coplanar")); });
  if (c.mode == CaseMode::noncoplanar && c.b.size() != kAllRows) r.fail("B", "mode noncoplanar needs 6 components");
  if (c.mode != CaseMode::noncoplanar && c.b.size() != kCoplanarRows) {
    r.fail("B", "mode " + to_string(c.mode) + " needs 4 components (use mode noncoplanar for 6)");
  }

  // κ.
  if (r.has("kappa")) {
    const json& k = r.raw("kappa");
    if (k.is_number()) {
      c.kappa_mode = KappaMode::given;
      c.kappa_given = k.get<double>();
      r.checked("kappa", [&] { return LinearModel(c.kappa_given).kappa(); });
    } else if (k.is_string()) {
      c.kappa_mode = r.checked("kappa", [&] { return parse_kappa_mode(k.get<std::string>()); });
    } else {
      r.fail("kappa", "must be \"zero\", \"j2\", \"fitted\" or a number");
    }
  }

  const Components point_default = default_point_components(c.mode);
  auto psi_of_point = [&](const Reader& p) {
    std::optional<double> psi = p.optional_number("psi_rad");
    if (p.has("rev") || p.has("u_deg")) {
      if (!c.rendezvous) p.fail("rev", "points by rev/u_deg need the top-level \"rendezvous\" point");
      const int rev = p.integer("rev");
      const double u = math::deg_to_rad(p.number("u_deg"));
      const double from_rev = p.checked("rev", [&] { return psi_of(*c.rendezvous, rev, u); });
      if (psi && std::abs(*psi - from_rev) > kPointConsistencyRad) {
        std::ostringstream msg;
        msg << "psi_rad " << *psi << " disagrees with rev/u_deg (" << from_rev << " rad)";
        p.fail("psi_rad", msg.str());
      }
      if (!psi) psi = from_rev;
    }
    if (!psi) p.fail("", "give psi_rad or rev and u_deg");
    if (*psi < 0.0) p.fail("psi_rad", "must be >= 0 (time-to-go before rendezvous)");
    return *psi;
  };

  if (r.has("points")) {
    const std::size_t n = r.array_size("points");
    for (std::size_t i = 0; i < n; ++i) {
      const Reader p = r.element("points", i);
      p.allow_only({"psi_rad", "rev", "u_deg", "components"});
      ApplicationPoint ap{psi_of_point(p), components_of(p, "components", point_default)};
      if (ap.components.lateral && c.b.size() == kCoplanarRows) p.fail("components", "W needs mode noncoplanar");
      c.points.push_back(ap);
    }
  }
  if (r.has("reference")) {
    const Reader ref = r.child("reference");
    ref.allow_only({"maneuvers", "total_dv_mps"});
    Strategy s;
    const std::size_t n = ref.array_size("maneuvers");
    for (std::size_t i = 0; i < n; ++i) {
      const Reader m = ref.element("maneuvers", i);
      m.allow_only({"psi_rad", "rev", "u_deg", "T_mps", "N_mps", "W_mps"});
      Maneuver man;
      man.psi_rad = psi_of_point(m);
      man.t_mps = m.optional_number("T_mps").value_or(0.0);
      man.n_mps = m.optional_number("N_mps").value_or(0.0);
      man.w_mps = m.optional_number("W_mps").value_or(0.0);
      s.maneuvers.push_back(man);
    }
    c.reference = normalized(std::move(s));
    c.reference_total_dv_mps = ref.optional_number("total_dv_mps");
  }
  if (c.kappa_mode == KappaMode::fitted && !c.reference) r.fail("kappa", "\"fitted\" needs a \"reference\" strategy");

  if (r.has("search")) {
    const Reader s = r.child("search");
    s.allow_only({"grid_step_deg", "windows"});
    if (!c.rendezvous) s.fail("windows", "windows need the top-level \"rendezvous\" point");
    c.search = SearchSpec{grid_step(s), parse_windows(s, "windows", point_default)};
    for (std::size_t i = 0; i < c.search->windows.size(); ++i) {
      if (c.search->windows[i].components.lateral && c.b.size() == kCoplanarRows) {
        s.element("windows", i).fail("components", "W needs mode noncoplanar");
      }
    }
  }
  if (r.has("split")) {
    const Reader s = r.child("split");
    s.allow_only({"alpha", "form"});
    SplitSpec spec;
    spec.alpha = s.optional_number("alpha").value_or(0.5);
    if (spec.alpha < 0.0 || spec.alpha > 1.0) s.fail("alpha", "must be within [0, 1]");
    const std::string form = s.optional_string("form").value_or(c.mode == CaseMode::noncoplanar ? "16" : "11");
    if (form == "11" || form == "15") {
      spec.form = WeightForm::uniform;
    } else if (form == "16") {
      if (c.b.size() != kAllRows) s.fail("form", "form 16 needs mode noncoplanar");
      spec.form = WeightForm::lateral_in_first;
    } else {
      s.fail("form", "must be \"11\", \"15\" or \"16\" (the seed's weight-matrix forms)");
    }
    if (form == "15" && c.b.size() != kAllRows) s.fail("form", "form 15 needs mode noncoplanar (use 11)");
    if (form == "11" && c.b.size() != kCoplanarRows) s.fail("form", "form 11 is coplanar (use 15 or 16)");
    c.split = spec;
  }
  if (r.has("optimum")) {
    const Reader o = r.child("optimum");
    o.allow_only({"grid_step_deg", "span_h", "psi_max_rad", "windows", "include_points", "components",
                  "cap_per_burn_mps", "cap_per_revolution_mps", "min_altitude_km"});
    OptimumSpec spec;
    spec.grid_step_rad = grid_step(o);
    const int spans = int(o.has("span_h")) + int(o.has("psi_max_rad")) + int(o.has("windows"));
    if (spans != 1) o.fail("", "give exactly one of span_h, psi_max_rad and windows");
    if (o.has("span_h")) {
      const double h = o.number("span_h");
      if (h <= 0.0 || h > 1000.0) o.fail("span_h", "must be within (0, 1000] h");
      spec.span_psi_rad = c.orbit.mean_motion_rad_per_s() * h * 3600.0;
    } else if (o.has("psi_max_rad")) {
      spec.span_psi_rad = o.number("psi_max_rad");
      if (*spec.span_psi_rad <= 0.0) o.fail("psi_max_rad", "must be positive");
    } else {
      if (!c.rendezvous) o.fail("windows", "windows need the top-level \"rendezvous\" point");
      spec.windows = parse_windows(o, "windows", point_default);
    }
    spec.include_points = o.optional_bool("include_points").value_or(true);
    if (o.has("components")) {
      spec.components = components_of(o, "components", default_optimum_components(c.mode));
      if (spec.components->lateral && c.b.size() == kCoplanarRows) o.fail("components", "W needs mode noncoplanar");
      if (!spec.components->lateral && c.b.size() == kAllRows) {
        o.fail("components", "mode noncoplanar needs W among the components");
      }
    }
    spec.cap_per_burn_mps = o.optional_number("cap_per_burn_mps");
    spec.cap_per_revolution_mps = o.optional_number("cap_per_revolution_mps");
    if (spec.cap_per_burn_mps && *spec.cap_per_burn_mps <= 0.0) o.fail("cap_per_burn_mps", "must be positive");
    if (spec.cap_per_revolution_mps && *spec.cap_per_revolution_mps <= 0.0) {
      o.fail("cap_per_revolution_mps", "must be positive");
    }
    if (o.is_null("min_altitude_km")) {
      spec.min_altitude_m.reset();
    } else if (o.has("min_altitude_km")) {
      const double h = o.number("min_altitude_km");
      const double ref_km = (c.orbit.semi_major_axis_m - c.orbit.earth.radius_m) / 1e3;
      if (h < 0.0) o.fail("min_altitude_km", "must be at least 0 km (null: no altitude constraint)");
      if (h >= ref_km) {
        o.fail("min_altitude_km", "must be below the station's orbit altitude (" + std::to_string(ref_km) + " km)");
      }
      spec.min_altitude_m = h * 1e3;
    }
    c.optimum = spec;
  }
  if (r.has("vehicle")) {
    const Reader v = r.child("vehicle");
    v.allow_only({"mass_kg", "thrust_n", "isp_s"});
    c.vehicle.mass_kg = v.optional_number("mass_kg").value_or(c.vehicle.mass_kg);
    c.vehicle.thrust_n = v.optional_number("thrust_n").value_or(c.vehicle.thrust_n);
    c.vehicle.isp_s = v.optional_number("isp_s").value_or(c.vehicle.isp_s);
    v.checked("", [&] { validate_vehicle(c.vehicle); });
  }
  if (r.has("propagation")) {
    const Reader p = r.child("propagation");
    p.allow_only({"enabled", "j2", "max_step_s"});
    c.propagate = p.optional_bool("enabled").value_or(true);
    c.propagation.j2 = p.optional_bool("j2").value_or(true);
    c.propagation.max_step_s = p.optional_number("max_step_s").value_or(10.0);
    if (c.propagation.max_step_s <= 0.0 || c.propagation.max_step_s > 600.0) {
      p.fail("max_step_s", "must be within (0, 600] s");
    }
  }
  return c;
}

RendezvousCase load_case_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseFileError(path + ": cannot open the case file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw CaseFileError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  return parse_case(j, path);
}

double case_kappa(const RendezvousCase& c) {
  try {
    return select_kappa(c.kappa_mode, c.orbit, c.reference ? &*c.reference : nullptr, c.b, c.kappa_given);
  } catch (const std::invalid_argument& e) {
    throw CaseFileError(c.source + ": kappa: " + e.what());
  }
}

std::vector<GridPoint> optimum_grid(const RendezvousCase& c) {
  if (!c.optimum) throw CaseFileError(c.source + ": optimum: missing (the constrained optimum needs its grid)");
  const OptimumSpec& o = *c.optimum;
  const RendezvousPoint rdv = c.rendezvous.value_or(RendezvousPoint{1, 0.0});
  std::vector<GridPoint> grid;
  try {
    if (o.span_psi_rad) {
      grid = uniform_grid(rdv, *o.span_psi_rad, o.grid_step_rad);
    } else {
      for (const auto& w : o.windows) {
        const auto g = window_grid(rdv, w, o.grid_step_rad);
        grid.insert(grid.end(), g.begin(), g.end());
      }
    }
    if (o.include_points) {
      for (const auto& p : c.points) grid.push_back({p.psi_rad, revolution_of(rdv, p.psi_rad)});
    }
  } catch (const std::invalid_argument& e) {
    throw CaseFileError(c.source + ": optimum: " + e.what());
  }
  return grid;
}

std::vector<SearchWindow> search_windows(const RendezvousCase& c) {
  if (!c.search) throw CaseFileError(c.source + ": search: missing (the search needs its windows)");
  std::vector<SearchWindow> out;
  for (std::size_t i = 0; i < c.search->windows.size(); ++i) {
    const auto& w = c.search->windows[i];
    SearchWindow sw;
    sw.components = w.components;
    try {
      for (const auto& g : window_grid(*c.rendezvous, w, c.search->grid_step_rad)) sw.psi_candidates_rad.push_back(g.psi_rad);
    } catch (const std::invalid_argument& e) {
      throw CaseFileError(c.source + ": search.windows[" + std::to_string(i) + "]: " + e.what());
    }
    out.push_back(std::move(sw));
  }
  return out;
}

namespace {

double window_points(const OrbitWindow& w, double step_rad) {
  if (!(step_rad > 0.0) || !std::isfinite(step_rad)) return 0.0;  // refused later, with its reason
  const double per_rev = std::floor(std::max(0.0, w.u_to_rad - w.u_from_rad) / step_rad + 1e-9) + 1.0;  // as window_grid
  const double revs = std::max(0.0, double(w.revolution_last) - double(w.revolution_first) + 1.0);
  return per_rev * revs;
}

}  // namespace

double grid_point_count(const RendezvousCase& c) {
  double points = 0.0;
  if (c.search)
    for (const auto& w : c.search->windows) points += window_points(w, c.search->grid_step_rad);
  if (c.optimum) {
    const auto& o = *c.optimum;
    if (o.span_psi_rad && o.grid_step_rad > 0.0) points += std::floor(std::max(0.0, *o.span_psi_rad) / o.grid_step_rad) + 2.0;
    for (const auto& w : o.windows) points += window_points(w, o.grid_step_rad);
    if (o.include_points) points += double(c.points.size());
  }
  return std::isfinite(points) ? points : std::numeric_limits<double>::max();
}

}  // namespace gnc::rendezvous
