#include "thermal/ssv_monitor_snapshot.hpp"

#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "snapshot/snapshot_json.hpp"
#include "thermal/ssv_thresholds_json.hpp"

namespace gnc::thermal {

using nlohmann::json;
namespace snap = gnc::snapshot;

namespace {

[[noreturn]] void refuse(const std::string& why) { throw std::invalid_argument("snapshot: " + why); }

// Non-zero entries of a mostly-zero accumulator: {"size": n, "unit": u, "runs": [zeros skipped, non-zero
// count, ...], "step": [v / u − previous v / u, ...]}. Non-zero entries come in runs (the sub-directions of
// a cell the cone boundary crossed), so the runs are few. The unit is the values' greatest common divisor:
// dwell grows by whole sample steps, so at 10 Hz it is 1e8 ns and the values shrink to sample counts
// (lossless for any sampling); neighbouring directions dwell alike, so the steps between them are small.
template <class T>
json sparse(const std::vector<T>& v) {
  json runs = json::array(), steps = json::array();
  T unit = 0;
  for (const T x : v) unit = std::gcd(unit, x);
  if (unit == 0) unit = 1;
  std::int64_t previous = 0;
  std::size_t i = 0;
  while (i < v.size()) {
    const std::size_t zeros_from = i;
    while (i < v.size() && v[i] == 0) ++i;
    if (i == v.size()) break;
    const std::size_t run_from = i;
    for (; i < v.size() && v[i] != 0; ++i) {
      const auto scaled = static_cast<std::int64_t>(v[i] / unit);
      steps.push_back(scaled - previous);
      previous = scaled;
    }
    runs.push_back(run_from - zeros_from);
    runs.push_back(i - run_from);
  }
  return {{"size", v.size()}, {"unit", unit}, {"runs", std::move(runs)}, {"step", std::move(steps)}};
}

template <class T>
std::vector<T> dense(const json& j, const char* key, std::size_t size, T max_value) {
  const json& s = snap::field(j, key);
  if (snap::value<std::size_t>(s, "size") != size) refuse(std::string(key) + " is for another direction grid");
  const auto unit = snap::value<std::int64_t>(s, "unit");
  const auto runs = snap::value<std::vector<std::size_t>>(s, "runs");
  const auto steps = snap::value<std::vector<std::int64_t>>(s, "step");
  if (runs.size() % 2 != 0) refuse(std::string(key) + ": runs are not pairs");
  if (unit <= 0 || unit > static_cast<std::int64_t>(max_value)) refuse(std::string(key) + ": unit out of range");
  const std::int64_t max_scaled = static_cast<std::int64_t>(max_value) / unit;
  std::vector<T> out(size, 0);
  std::size_t next = 0, k = 0;
  std::int64_t scaled = 0;
  for (std::size_t r = 0; r < runs.size(); r += 2) {
    const std::size_t zeros = runs[r], count = runs[r + 1];
    if (count == 0 || zeros > size - next || count > size - next - zeros) refuse(std::string(key) + ": index out of range");
    if (count > steps.size() - k) refuse(std::string(key) + ": fewer steps than the runs need");
    next += zeros;
    for (std::size_t n = 0; n < count; ++n, ++k, ++next) {
      // Both in [−max_scaled, max_scaled] before the sum, so it cannot overflow.
      if (steps[k] < -max_scaled || steps[k] > max_scaled) refuse(std::string(key) + ": value out of range");
      scaled += steps[k];
      if (scaled <= 0 || scaled > max_scaled) refuse(std::string(key) + ": value out of range");
      out[next] = static_cast<T>(scaled * unit);
    }
  }
  if (k != steps.size()) refuse(std::string(key) + ": more steps than the runs hold");
  return out;
}

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
std::optional<double> optional_number_from(const json& j, const char* key) {
  if (snap::field(j, key).is_null()) return std::nullopt;
  return snap::finite_number(j, key);
}

json run_json(const SsvWindowRun& r) { return {r.t_start_s, r.t_end_s, r.t_worst_s, r.min_avg_rate_deg_per_min}; }
SsvWindowRun run_from(const json& j) {
  const auto v = j.get<std::vector<double>>();
  if (v.size() != 4) refuse("a window run is not 4 numbers");
  for (double x : v)
    if (!std::isfinite(x)) refuse("a window run is not finite");
  return {v[0], v[1], v[2], v[3]};
}

}  // namespace

struct SsvMonitorCodec {
  static json encode(const SsvMonitor& m) {
    json j = snap::header(kSsvMonitorSnapshotSchema, kSsvMonitorSnapshotVersion);
    j["thresholds"] = thresholds_json(m.thresholds_);
    j["last_sample"] = m.last_ ? json{m.last_->t_s, m.last_->sun_B.x(), m.last_->sun_B.y(), m.last_->sun_B.z(), m.last_->sunlit}
                               : json(nullptr);
    j["last_cum_deg"] = m.last_cum_deg_;
    j["dark_count"] = m.dark_count_;
    j["samples_seen"] = m.samples_seen_;
    j["last_rate_deg_per_min"] = optional_number(m.last_rate_);

    json t = json::array(), cum = json::array(), runs = json::array();
    for (const auto& e : m.window_) {
      t.push_back(e.t_s);
      cum.push_back(e.cum_deg);
      if (runs.empty() || (runs.size() % 2 == 1) != (e.sunlit == m.window_.front().sunlit)) runs.push_back(0);
      runs.back() = runs.back().get<std::size_t>() + 1;
    }
    j["window"] = {{"t_s", std::move(t)},
                   {"cum_deg", std::move(cum)},
                   {"first_sunlit", !m.window_.empty() && m.window_.front().sunlit},
                   {"sunlit_runs", std::move(runs)},
                   {"first_dark_through", m.window_.empty() ? 0 : m.window_.front().dark_through}};

    const RateSummary& r = m.rate_;
    json closed = json::array();
    for (const auto& run : r.runs_) closed.push_back(run_json(run));
    j["rate"] = {{"defined", r.defined_},
                 {"min_avg_deg_per_min", optional_number(r.min_avg_)},
                 {"min_t_s", optional_number(r.min_t_)},
                 {"open_run", r.open_run_ ? run_json(*r.open_run_) : json(nullptr)},
                 {"runs", std::move(closed)}};

    j["dwell"] = {{"cell_full_ns", sparse(m.cell_full_ns_)},
                  {"sub_ns", sparse(m.sub_ns_)},
                  {"cell_sub_max_ns", sparse(m.cell_sub_max_ns_)},
                  {"cell_sub_argmax", sparse(m.cell_sub_argmax_)},
                  {"best_ns", m.best_ns_},
                  {"best_index", m.best_index_},
                  {"axis_ns", m.axis_ns_}};
    return j;
  }

  static void decode(SsvMonitor& m, const json& j) {
    check_same_thresholds(snap::field(j, "thresholds"), m.thresholds_);

    std::optional<SunSample> last;
    if (const json& l = snap::field(j, "last_sample"); !l.is_null()) {
      if (!l.is_array() || l.size() != 5 || !l[4].is_boolean()) refuse("'last_sample' is not [t, x, y, z, sunlit]");
      SunSample s;
      s.t_s = l[0].get<double>();
      s.sun_B = math::Vec3(l[1].get<double>(), l[2].get<double>(), l[3].get<double>());
      s.sunlit = l[4].get<bool>();
      if (!std::isfinite(s.t_s) || !s.sun_B.allFinite()) refuse("'last_sample' is not finite");
      last = s;
    }
    const double last_cum = snap::finite_number(j, "last_cum_deg");
    const auto dark_count = snap::value<std::size_t>(j, "dark_count");
    const auto samples_seen = snap::value<std::size_t>(j, "samples_seen");
    const auto last_rate = optional_number_from(j, "last_rate_deg_per_min");

    const json& w = snap::field(j, "window");
    const auto t = snap::value<std::vector<double>>(w, "t_s");
    const auto cum = snap::value<std::vector<double>>(w, "cum_deg");
    const auto runs = snap::value<std::vector<std::size_t>>(w, "sunlit_runs");
    const bool first_sunlit = snap::value<bool>(w, "first_sunlit");
    std::size_t dark_through = snap::value<std::size_t>(w, "first_dark_through");
    if (t.size() != cum.size()) refuse("window columns differ in length");
    std::deque<SsvMonitor::Entry> window;
    std::size_t i = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const bool sunlit = (r % 2 == 0) == first_sunlit;
      if (runs[r] == 0 || runs[r] > t.size() - i) refuse("window sunlit runs do not cover the window");
      for (std::size_t n = 0; n < runs[r]; ++n, ++i) {
        if (!std::isfinite(t[i]) || !std::isfinite(cum[i])) refuse("window entry not finite");
        if (i > 0 && !(t[i] > t[i - 1])) refuse("window times do not increase");
        if (i > 0 && !sunlit) ++dark_through;  // the first entry's count is stored
        window.push_back({t[i], cum[i], sunlit, dark_through});
      }
    }
    if (i != t.size()) refuse("window sunlit runs do not cover the window");
    if (last.has_value() != !window.empty() || (last && samples_seen == 0))
      refuse("last sample and window disagree");
    if (last && (window.back().t_s != last->t_s || window.back().cum_deg != last_cum ||
                 window.back().sunlit != last->sunlit || window.back().dark_through != dark_count))
      refuse("the last sample is not the newest window entry");
    if (!last && (samples_seen != 0 || dark_count != 0 || last_cum != 0.0)) refuse("counts without samples");

    const json& r = snap::field(j, "rate");
    RateSummary rate(m.thresholds_);
    rate.defined_ = snap::value<std::size_t>(r, "defined");
    rate.min_avg_ = optional_number_from(r, "min_avg_deg_per_min");
    rate.min_t_ = optional_number_from(r, "min_t_s");
    if (rate.min_avg_.has_value() != rate.min_t_.has_value() || rate.min_avg_.has_value() != (rate.defined_ > 0))
      refuse("rate minimum and defined-window count disagree");
    if (const json& o = snap::field(r, "open_run"); !o.is_null()) rate.open_run_ = run_from(o);
    for (const json& run : snap::field(r, "runs")) rate.runs_.push_back(run_from(run));

    const json& d = snap::field(j, "dwell");
    const DirectionGrid& grid = *m.grid_;
    constexpr std::int64_t kMaxNs = std::numeric_limits<std::int64_t>::max();
    auto cell_full = dense<std::int64_t>(d, "cell_full_ns", grid.cell_count(), kMaxNs);
    auto sub = dense<std::int64_t>(d, "sub_ns", grid.direction_count(), kMaxNs);
    auto cell_sub_max = dense<std::int64_t>(d, "cell_sub_max_ns", grid.cell_count(), kMaxNs);
    auto argmax = dense<std::uint8_t>(d, "cell_sub_argmax", grid.cell_count(), DirectionGrid::kSubPerCell - 1);
    const auto best_ns = snap::value<std::int64_t>(d, "best_ns");
    const auto best_index = snap::value<std::size_t>(d, "best_index");
    const auto axis_ns = snap::value<std::array<std::int64_t, 6>>(d, "axis_ns");
    if (best_index >= grid.direction_count()) refuse("best direction index out of range");
    if (best_ns < 0) refuse("negative dwell");
    for (std::int64_t a : axis_ns)
      if (a < 0) refuse("negative axis dwell");

    m.last_ = last;
    m.last_cum_deg_ = last_cum;
    m.window_ = std::move(window);
    m.dark_count_ = dark_count;
    m.samples_seen_ = samples_seen;
    m.last_rate_ = last_rate;
    m.rate_ = std::move(rate);
    m.cell_full_ns_ = std::move(cell_full);
    m.sub_ns_ = std::move(sub);
    m.cell_sub_max_ns_ = std::move(cell_sub_max);
    m.cell_sub_argmax_ = std::move(argmax);
    m.best_ns_ = best_ns;
    m.best_index_ = best_index;
    m.axis_ns_ = axis_ns;
  }
};

json snapshot(const SsvMonitor& monitor) { return SsvMonitorCodec::encode(monitor); }

void restore(SsvMonitor& monitor, const json& j) {
  snap::check_header(j, kSsvMonitorSnapshotSchema, kSsvMonitorSnapshotVersion);
  try {
    SsvMonitorCodec::decode(monitor, j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kSsvMonitorSnapshotSchema) + " " + e.what());
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string(kSsvMonitorSnapshotSchema) + " snapshot: " + e.what());
  }
}

}  // namespace gnc::thermal
